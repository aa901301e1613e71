//! JSBSim `<table>`: one, two or three dimensions, looked up as `FGTable`
//! does: linear interpolation between breakpoints and clamping (the end
//! value) outside them, never extrapolation.

use super::xml::{elements, err_at, line_of, number, text_of};
use crate::Result;
use roxmltree::Node;

/// Most numbers in one table (a hostile file must not allocate without bound).
pub const MAX_TABLE_VALUES: usize = 1_000_000;

/// A lookup key: a property index and its sign (a `-` before the name).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Key {
    pub prop: usize,
    pub sign: f64,
}

/// One 2-D grid (a 1-D table is a grid with one column and no column keys).
#[derive(Debug, Clone, PartialEq)]
pub struct Grid {
    /// Row breakpoints (ascending).
    pub rows: Vec<f64>,
    /// Column breakpoints (empty for 1-D).
    pub cols: Vec<f64>,
    /// Row-major values, `rows.len() * max(cols.len(), 1)`.
    pub data: Vec<f64>,
}

/// A table with its lookup keys.
#[derive(Debug, Clone, PartialEq)]
pub struct Table {
    pub row: Key,
    pub col: Option<Key>,
    pub tab: Option<Key>,
    /// Breakpoints of the third dimension (empty unless 3-D).
    pub tab_breaks: Vec<f64>,
    /// One grid (1-D, 2-D) or one per `tab_breaks` entry (3-D).
    pub grids: Vec<Grid>,
    pub line: usize,
}

/// Interval and factor of `key` among ascending `b`, as FGTable: clamp at the
/// ends (factor 0 at the first, 1 at the last interval's end).
fn locate(b: &[f64], key: f64) -> (usize, usize, f64) {
    let n = b.len();
    if n < 2 {
        return (0, 0, 0.0);
    }
    if key <= b[0] {
        return (0, 1, 0.0);
    }
    if key >= b[n - 1] {
        return (n - 2, n - 1, 1.0);
    }
    // first r with b[r] >= key, r in 1..n-1
    let r = b.partition_point(|&x| x < key).clamp(1, n - 1);
    let span = b[r] - b[r - 1];
    let f = if span != 0.0 {
        ((key - b[r - 1]) / span).min(1.0)
    } else {
        1.0
    };
    (r - 1, r, f)
}

impl Grid {
    fn at(&self, r: usize, c: usize) -> f64 {
        let nc = self.cols.len().max(1);
        self.data.get(r * nc + c).copied().unwrap_or(f64::NAN)
    }

    /// FGTable::GetValue(rowKey) / GetValue(rowKey, colKey), same arithmetic.
    pub fn value(&self, row_key: f64, col_key: f64) -> f64 {
        if self.cols.len() <= 1 {
            // FGTable::GetValue(key): the end values themselves outside.
            let n = self.rows.len();
            if n == 0 {
                return f64::NAN;
            }
            if row_key <= self.rows[0] {
                return self.at(0, 0);
            }
            if row_key >= self.rows[n - 1] {
                return self.at(n - 1, 0);
            }
        }
        let (r0, r1, rf) = locate(&self.rows, row_key);
        if self.cols.len() <= 1 {
            let (lo, hi) = (self.at(r0, 0), self.at(r1, 0));
            return rf * (hi - lo) + lo;
        }
        let (c0, c1, cf) = locate(&self.cols, col_key);
        let col1 = rf * (self.at(r1, c0) - self.at(r0, c0)) + self.at(r0, c0);
        let col2 = rf * (self.at(r1, c1) - self.at(r0, c1)) + self.at(r0, c1);
        col1 + cf * (col2 - col1)
    }
}

impl Table {
    /// Look the table up; `get` gives a property's current value.
    pub fn value(&self, get: &dyn Fn(usize) -> f64) -> f64 {
        let k = |key: &Key| key.sign * get(key.prop);
        let row = k(&self.row);
        let col = self.col.as_ref().map(k).unwrap_or(0.0);
        if self.grids.len() == 1 {
            return self.grids[0].value(row, col);
        }
        let t = self.tab.as_ref().map(k).unwrap_or(0.0);
        // FGTable::GetValue(row, col, table): the end tables themselves outside.
        if let (Some(first), Some(last)) = (self.tab_breaks.first(), self.tab_breaks.last()) {
            if t <= *first {
                return self.grids[0].value(row, col);
            }
            if t >= *last {
                return self.grids[self.grids.len() - 1].value(row, col);
            }
        }
        let (t0, t1, tf) = locate(&self.tab_breaks, t);
        let (a, b) = (
            self.grids[t0].value(row, col),
            self.grids[t1].value(row, col),
        );
        if tf == 0.0 {
            return a;
        }
        tf * (b - a) + a
    }

    /// Breakpoints looked up on property `prop` (any dimension).
    pub fn breakpoints_of(&self, prop: usize) -> Vec<f64> {
        let mut out = Vec::new();
        if self.row.prop == prop {
            for g in &self.grids {
                out.extend_from_slice(&g.rows);
            }
        }
        if self.col.map(|k| k.prop) == Some(prop) {
            for g in &self.grids {
                out.extend_from_slice(&g.cols);
            }
        }
        if self.tab.map(|k| k.prop) == Some(prop) {
            out.extend_from_slice(&self.tab_breaks);
        }
        out
    }
}

/// Parse the numbers of one `<tableData>` into a grid. `two_d`: the first
/// line holds the column breakpoints.
pub fn parse_grid(node: &Node, two_d: bool, budget: &mut usize) -> Result<Grid> {
    let text = text_of(node);
    let mut lines = text.lines().map(str::trim).filter(|l| !l.is_empty());
    let mut cols = Vec::new();
    if two_d {
        let first = lines
            .next()
            .ok_or_else(|| err_at(node, "a 2-D table needs a first line of column breakpoints"))?;
        for tok in first.split_whitespace() {
            cols.push(number(node, tok)?);
        }
        if cols.is_empty() {
            return Err(err_at(node, "no column breakpoints"));
        }
        check_ascending(node, &cols, "column breakpoints")?;
    }
    let width = cols.len().max(1) + 1;
    let (mut rows, mut data) = (Vec::new(), Vec::new());
    for (i, l) in lines.enumerate() {
        let toks: Vec<&str> = l.split_whitespace().collect();
        if toks.len() != width {
            return Err(err_at(
                node,
                format!(
                    "data row {} has {} numbers, expected {width} (a breakpoint and {} values)",
                    i + 1,
                    toks.len(),
                    width - 1
                ),
            ));
        }
        if *budget < width {
            return Err(err_at(
                node,
                format!("the table has more than {MAX_TABLE_VALUES} numbers"),
            ));
        }
        *budget -= width;
        rows.push(number(node, toks[0])?);
        for t in &toks[1..] {
            data.push(number(node, t)?);
        }
    }
    if rows.is_empty() {
        return Err(err_at(node, "the table has no data rows"));
    }
    check_ascending(node, &rows, "row breakpoints")?;
    Ok(Grid { rows, cols, data })
}

fn check_ascending(node: &Node, b: &[f64], what: &str) -> Result<()> {
    for (i, w) in b.windows(2).enumerate() {
        if w[1] < w[0] {
            return Err(err_at(
                node,
                format!(
                    "{what} decrease at position {}: {} then {}",
                    i + 2,
                    w[0],
                    w[1]
                ),
            ));
        }
    }
    Ok(())
}

/// Parse a `<table>` whose independent variables are already resolved to
/// keys (row, column, table) by the caller.
pub fn parse_table(node: &Node, row: Key, col: Option<Key>, tab: Option<Key>) -> Result<Table> {
    let mut budget = MAX_TABLE_VALUES;
    let datas: Vec<Node> = elements(*node)
        .filter(|c| c.tag_name().name() == "tableData")
        .collect();
    if datas.is_empty() {
        return Err(err_at(node, "a table needs <tableData>"));
    }
    let (mut grids, mut tab_breaks) = (Vec::new(), Vec::new());
    if tab.is_some() {
        for d in &datas {
            let bp = d
                .attribute("breakPoint")
                .ok_or_else(|| err_at(d, "a 3-D table's <tableData> needs breakPoint"))?;
            tab_breaks.push(number(d, bp)?);
            grids.push(parse_grid(d, col.is_some(), &mut budget)?);
        }
        check_ascending(node, &tab_breaks, "tableData breakPoints")?;
    } else {
        if datas.len() > 1 {
            return Err(err_at(
                &datas[1],
                "more than one <tableData> needs a third independentVar (lookup=\"table\")",
            ));
        }
        grids.push(parse_grid(&datas[0], col.is_some(), &mut budget)?);
    }
    Ok(Table {
        row,
        col,
        tab,
        tab_breaks,
        grids,
        line: line_of(node),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn locate_clamps_and_interpolates() {
        let b = [0.0, 1.0, 3.0];
        assert_eq!(locate(&b, -1.0), (0, 1, 0.0));
        assert_eq!(locate(&b, 5.0), (1, 2, 1.0));
        assert_eq!(locate(&b, 2.0), (1, 2, 0.5));
        assert_eq!(locate(&b, 1.0), (0, 1, 1.0));
        assert_eq!(locate(&[2.0], 7.0), (0, 0, 0.0));
    }

    #[test]
    fn two_d_bilinear() {
        let g = Grid {
            rows: vec![0.0, 1.0],
            cols: vec![0.0, 2.0],
            data: vec![0.0, 2.0, 1.0, 3.0],
        };
        // f = r + c
        assert!((g.value(0.25, 1.0) - 1.25).abs() < 1e-15);
        assert!((g.value(-4.0, 9.0) - 2.0).abs() < 1e-15);
    }
}
