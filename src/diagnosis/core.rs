//! Minimal conflicting subsets of a list of items under a monotone test (a superset of a
//! conflicting set conflicts): one core by QuickXplain's divide and conquer (Junker 2004, as
//! Spectra's QuickCore uses it: Maoz and Shalom, ICSE 2021), all of them by a hitting-set
//! tree over the cores found (Reiter 1987; Spectra's Punch), with a bound.
//!
//! The test is a realizability solve, so every answer is remembered, and a set that contains
//! a known core is known to conflict without a solve.

use std::collections::{BTreeSet, HashMap};

/// Sets of item indices (sorted).
pub type Items = Vec<usize>;

/// The search state: the test, its remembered answers and the cores found.
pub struct Search<'t, E> {
    test: &'t mut dyn FnMut(&[usize]) -> Result<bool, E>,
    answers: HashMap<Items, bool>,
    /// Solves run (answers not remembered).
    pub tests: usize,
    cores: Vec<Items>,
    /// Conflicting sets found that are not known to be minimal.
    conflicting: Vec<Items>,
}

impl<'t, E> Search<'t, E> {
    /// A search whose test says whether a (sorted) set of items conflicts.
    pub fn new(test: &'t mut dyn FnMut(&[usize]) -> Result<bool, E>) -> Self {
        Self {
            test,
            answers: HashMap::new(),
            tests: 0,
            cores: Vec::new(),
            conflicting: Vec::new(),
        }
    }

    /// Whether `set` conflicts (remembered; answered without a solve when it contains a
    /// known core).
    ///
    /// # Errors
    /// The test's.
    pub fn conflicts(&mut self, set: &BTreeSet<usize>) -> Result<bool, E> {
        let key: Items = set.iter().copied().collect();
        if let Some(&known) = self.answers.get(&key) {
            return Ok(known);
        }
        if self.cores.iter().any(|c| c.iter().all(|i| set.contains(i))) {
            return Ok(true);
        }
        // The test is monotone: a subset of a set that does not conflict does not either,
        // a superset of one that does, does.
        let within = |known: &Items| known.iter().all(|i| set.contains(i));
        if self.answers.iter().any(|(known, &c)| c && within(known)) {
            return Ok(true);
        }
        let holds = |known: &Items| set.iter().all(|i| known.binary_search(i).is_ok());
        if self.answers.iter().any(|(known, &c)| !c && holds(known)) {
            return Ok(false);
        }
        self.tests += 1;
        let answer = (self.test)(&key)?;
        self.answers.insert(key, answer);
        Ok(answer)
    }

    /// A conflicting set found so far (a core, or a core's rest with its
    /// [`Self::replacement`]) that lies within `set`, the smallest.
    pub fn conflict_within(&self, set: &BTreeSet<usize>) -> Option<Items> {
        self.cores
            .iter()
            .chain(&self.conflicting)
            .filter(|c| c.iter().all(|i| set.contains(i)))
            .min_by_key(|c| c.len())
            .cloned()
    }

    /// A minimal conflicting subset of `items`, which must conflict as a whole. `items` earlier
    /// in the list are kept in preference to later ones.
    ///
    /// # Errors
    /// The test's.
    pub fn one_core(&mut self, items: &[usize]) -> Result<Items, E> {
        let mut core = if self.conflicts(&BTreeSet::new())? {
            Vec::new()
        } else {
            self.quickxplain(&BTreeSet::new(), false, items)?
        };
        core.sort_unstable();
        if !self.cores.contains(&core) {
            self.cores.push(core.clone());
        }
        Ok(core)
    }

    /// A minimal set of the items outside `core` that conflicts together with the rest of
    /// `core` once the items `left_out` (of `core`) are gone: what takes their place in the
    /// conflict. `items` without `left_out` must conflict; earlier items are preferred, and
    /// the first outside `core` is tried alone first. QuickXplain with the rest of the core
    /// as its background: a conflict without `left_out` usually differs from `core` in a few
    /// lines, so this asks far fewer questions than a new core over all the items.
    ///
    /// # Errors
    /// The test's.
    pub fn replacement(
        &mut self,
        core: &[usize],
        left_out: &BTreeSet<usize>,
        items: &[usize],
    ) -> Result<Items, E> {
        let rest: BTreeSet<usize> = core
            .iter()
            .copied()
            .filter(|i| !left_out.contains(i))
            .collect();
        let others: Vec<usize> = items
            .iter()
            .copied()
            .filter(|i| !left_out.contains(i) && !core.contains(i))
            .collect();
        if others.is_empty() || self.conflicts(&rest)? {
            return Ok(Vec::new());
        }
        // The first candidate alone, as a guess (the caller orders the items by how likely
        // each is to take the place of `left_out`): one question when it is right.
        let mut guess = rest.clone();
        guess.insert(others[0]);
        if self.conflicts(&guess)? {
            self.conflicting.push(guess.into_iter().collect());
            return Ok(vec![others[0]]);
        }
        let mut added = self.quickxplain(&rest, false, &others)?;
        added.sort_unstable();
        let conflict: Items = rest.iter().copied().chain(added.iter().copied()).collect();
        self.conflicting.push(conflict);
        Ok(added)
    }

    /// QuickXplain: a minimal `X ⊆ candidates` with `background ∪ X` conflicting, given that
    /// `background ∪ candidates` conflicts. `grew` says whether the background changed since
    /// it was last known not to conflict.
    fn quickxplain(
        &mut self,
        background: &BTreeSet<usize>,
        grew: bool,
        candidates: &[usize],
    ) -> Result<Items, E> {
        if grew && self.conflicts(background)? {
            return Ok(Vec::new());
        }
        if candidates.len() == 1 {
            return Ok(candidates.to_vec());
        }
        let (first, second) = candidates.split_at(candidates.len() / 2);
        let mut with_first = background.clone();
        with_first.extend(first);
        let from_second = self.quickxplain(&with_first, !first.is_empty(), second)?;
        let mut with_core = background.clone();
        with_core.extend(&from_second);
        let from_first = self.quickxplain(&with_core, !from_second.is_empty(), first)?;
        let mut out = from_first;
        out.extend(from_second);
        Ok(out)
    }

    /// Every minimal conflicting subset of `items` (which must conflict), up to `bound` of
    /// them, and whether the list is complete. Each core found is hit by leaving out one of
    /// its items, and the rest searched again, so every core is reached (Reiter's tree).
    ///
    /// # Errors
    /// The test's.
    pub fn all_cores(&mut self, items: &[usize], bound: usize) -> Result<(Vec<Items>, bool), E> {
        let mut found: Vec<Items> = Vec::new();
        let mut visited: BTreeSet<Items> = BTreeSet::new();
        let mut pending: Vec<Items> = vec![Vec::new()];
        while let Some(left_out) = pending.pop() {
            if !visited.insert(left_out.clone()) {
                continue;
            }
            let rest: Vec<usize> = items
                .iter()
                .copied()
                .filter(|i| !left_out.contains(i))
                .collect();
            let rest_set: BTreeSet<usize> = rest.iter().copied().collect();
            let known = found
                .iter()
                .find(|c| c.iter().all(|i| rest_set.contains(i)))
                .cloned();
            let core = match known {
                Some(core) => core,
                None => {
                    if !self.conflicts(&rest_set)? {
                        continue;
                    }
                    if found.len() >= bound {
                        return Ok((found, false));
                    }
                    let core = self.one_core(&rest)?;
                    found.push(core.clone());
                    core
                }
            };
            for &item in &core {
                let mut next = left_out.clone();
                next.push(item);
                next.sort_unstable();
                pending.push(next);
            }
        }
        Ok((found, true))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A test that conflicts when the set contains one of `cores`.
    fn search_for(cores: Vec<Vec<usize>>, items: usize, bound: usize) -> (Vec<Items>, bool) {
        let mut test = |set: &[usize]| -> Result<bool, ()> {
            Ok(cores.iter().any(|c| c.iter().all(|i| set.contains(i))))
        };
        let mut search = Search::new(&mut test);
        let all: Vec<usize> = (0..items).collect();
        search.all_cores(&all, bound).unwrap()
    }

    #[test]
    fn finds_every_core_and_only_minimal_ones() {
        let cores = vec![vec![1, 4], vec![2, 3, 7], vec![0], vec![4, 5, 6]];
        let (mut found, complete) = search_for(cores.clone(), 9, 100);
        found.sort();
        let mut want = cores;
        want.sort();
        assert!(complete);
        assert_eq!(found, want);
    }

    #[test]
    fn stops_at_the_bound_and_says_so() {
        let cores = vec![vec![0], vec![1], vec![2]];
        let (found, complete) = search_for(cores, 3, 2);
        assert_eq!(found.len(), 2);
        assert!(!complete);
    }

    #[test]
    fn one_core_is_minimal_and_needs_few_tests() {
        let core = [3, 17, 40];
        let mut test =
            |set: &[usize]| -> Result<bool, ()> { Ok(core.iter().all(|i| set.contains(i))) };
        let mut search = Search::new(&mut test);
        let items: Vec<usize> = (0..64).collect();
        assert_eq!(search.one_core(&items).unwrap(), vec![3, 17, 40]);
        // Deletion one by one would take 64 tests.
        assert!(search.tests < 40, "{} tests", search.tests);
    }

    #[test]
    fn an_empty_core_when_nothing_is_needed_to_conflict() {
        let mut test = |_: &[usize]| -> Result<bool, ()> { Ok(true) };
        let mut search = Search::new(&mut test);
        assert_eq!(search.one_core(&[0, 1, 2]).unwrap(), Vec::<usize>::new());
    }
}
