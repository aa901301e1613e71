//! Evaluation order of a model's definitions: both importers' files define
//! values in terms of each other (DAVE-ML `variableDef`s, JSBSim
//! `function`s), in any order in the file, and a cycle is an error.

/// A depth-first topological order of nodes `0..deps.len()`, where
/// `deps[v]` lists the nodes `v` needs; every node comes after what it
/// needs. On a cycle, `Err` holds it as a path `w, ..., v, w` (each needs the
/// next; the first and last are the same node), for the caller's message.
/// Iterative, so a deep dependency chain in a hostile file cannot overflow
/// the stack. A dependency index out of range is ignored (the caller has
/// already refused undefined references).
pub fn dependency_order(deps: &[Vec<usize>]) -> Result<Vec<usize>, Vec<usize>> {
    let n = deps.len();
    // 0 = unvisited, 1 = on the stack, 2 = done
    let mut state = vec![0u8; n];
    let mut order = Vec::with_capacity(n);
    for start in 0..n {
        if state[start] != 0 {
            continue;
        }
        let mut stack: Vec<(usize, usize)> = vec![(start, 0)];
        state[start] = 1;
        while let Some(&mut (v, ref mut k)) = stack.last_mut() {
            if let Some(&w) = deps[v].get(*k) {
                *k += 1;
                match state.get(w) {
                    Some(0) => {
                        state[w] = 1;
                        stack.push((w, 0));
                    }
                    Some(1) => {
                        let pos = stack.iter().position(|(x, _)| *x == w).unwrap_or(0);
                        let mut cycle: Vec<usize> = stack[pos..].iter().map(|(x, _)| *x).collect();
                        cycle.push(w);
                        return Err(cycle);
                    }
                    _ => {}
                }
            } else {
                state[v] = 2;
                order.push(v);
                stack.pop();
            }
        }
    }
    Ok(order)
}

#[cfg(test)]
mod tests {
    use super::dependency_order;

    #[test]
    fn every_node_comes_after_what_it_needs() {
        // 0 needs 2 and 1, 1 needs 3, 2 needs 3, 4 needs nothing
        let deps = vec![vec![2, 1], vec![3], vec![3], vec![], vec![]];
        let order = dependency_order(&deps).expect("no cycle");
        assert_eq!(order.len(), 5);
        let pos = |x: usize| order.iter().position(|&y| y == x).unwrap();
        for (v, d) in deps.iter().enumerate() {
            for &w in d {
                assert!(pos(w) < pos(v), "{w} before {v} in {order:?}");
            }
        }
    }

    #[test]
    fn a_cycle_comes_back_as_its_path() {
        // 0 -> 1 -> 2 -> 1
        let deps = vec![vec![1], vec![2], vec![1]];
        assert_eq!(dependency_order(&deps), Err(vec![1, 2, 1]));
        assert_eq!(dependency_order(&[vec![0]]), Err(vec![0, 0]));
    }

    #[test]
    fn a_long_chain_does_not_recurse() {
        let deps: Vec<Vec<usize>> = (0..200_000)
            .map(|i| if i == 0 { vec![] } else { vec![i - 1] })
            .collect();
        let order = dependency_order(&deps).expect("no cycle");
        assert_eq!(order.first(), Some(&0));
        assert_eq!(order.len(), 200_000);
    }
}
