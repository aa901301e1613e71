//! The coefficients of a file before they become curves: [`Coef`] and the small
//! linear map [`CoefMap`] by name, shared by the parsers, the conversion and the rotation.

use std::borrow::Borrow;

/// The coefficients of a file by name: a vector searched linearly (at most 25
/// entries, looked up by name, never iterated in key order). A `BTreeMap` here
/// instantiated the B-tree's insert/remove/clone code for each key type, ~10 kB of
/// the wasm module.
#[derive(Debug, Clone)]
pub(crate) struct CoefMap<K>(Vec<(K, Coef)>);

impl<K> Default for CoefMap<K> {
    fn default() -> Self {
        CoefMap(Vec::new())
    }
}

impl<K: PartialEq> CoefMap<K> {
    pub(crate) fn new() -> Self {
        Self::default()
    }

    fn position<Q: PartialEq + ?Sized>(&self, k: &Q) -> Option<usize>
    where
        K: Borrow<Q>,
    {
        self.0.iter().position(|(x, _)| x.borrow() == k)
    }

    /// Insert or replace (the old value is returned, like `BTreeMap::insert`).
    pub(crate) fn insert(&mut self, k: K, v: Coef) -> Option<Coef> {
        match self.position(&k) {
            Some(i) => Some(std::mem::replace(&mut self.0[i].1, v)),
            None => {
                self.0.push((k, v));
                None
            }
        }
    }

    pub(crate) fn get<Q: PartialEq + ?Sized>(&self, k: &Q) -> Option<&Coef>
    where
        K: Borrow<Q>,
    {
        self.position(k).map(|i| &self.0[i].1)
    }

    pub(crate) fn get_mut<Q: PartialEq + ?Sized>(&mut self, k: &Q) -> Option<&mut Coef>
    where
        K: Borrow<Q>,
    {
        self.position(k).map(|i| &mut self.0[i].1)
    }

    pub(crate) fn contains_key<Q: PartialEq + ?Sized>(&self, k: &Q) -> bool
    where
        K: Borrow<Q>,
    {
        self.position(k).is_some()
    }

    pub(crate) fn remove<Q: PartialEq + ?Sized>(&mut self, k: &Q) -> Option<Coef>
    where
        K: Borrow<Q>,
    {
        self.position(k).map(|i| self.0.remove(i).1)
    }

    pub(crate) fn values_mut(&mut self) -> impl Iterator<Item = &mut Coef> {
        self.0.iter_mut().map(|(_, v)| v)
    }
}

/// One coefficient or derivative before it becomes a [`Curve`].
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum Coef {
    Const(f64),
    /// c0 + c1 alpha + ..., alpha in radians.
    Poly(Vec<f64>),
    /// Values over the file's `alpha_deg` grid.
    Table(Vec<f64>),
}

impl Coef {
    /// Value at grid row `i` (alpha `a` in radians).
    pub(crate) fn at(&self, i: usize, a: f64) -> f64 {
        match self {
            Coef::Const(c) => *c,
            Coef::Poly(p) => p.iter().rev().fold(0.0, |acc, c| acc * a + c),
            Coef::Table(v) => v.get(i).copied().unwrap_or(0.0),
        }
    }

    pub(crate) fn scaled(&self, k: f64) -> Coef {
        match self {
            Coef::Const(c) => Coef::Const(c * k),
            Coef::Poly(p) => Coef::Poly(p.iter().map(|c| c * k).collect()),
            Coef::Table(v) => Coef::Table(v.iter().map(|c| c * k).collect()),
        }
    }
}
