//! The lines a core search ranges over, and a core's lines as the file has them: section,
//! line number, formula, and what deleting each from the file does.

use super::core::Search;
use super::trials::Trials;
use super::{CoreLine, Dropping, FileVerdict, LineRef, section_name};
use crate::game::{GameError, SymbolicGame};
use crate::ir::logic::{F, Formula, Part, Section};
use crate::load::Loaded;
use std::cell::RefCell;
use std::collections::{BTreeSet, HashMap, HashSet};
use std::sync::Arc;

/// The written formulas of `sections` (a formula a reader added, such as a structuredslugs
/// range constraint, is always kept).
pub(super) fn written(loaded: &Loaded, game: &SymbolicGame, sections: &[Section]) -> Vec<Part> {
    sections
        .iter()
        .flat_map(|&section| {
            (0..game.formula_count(section)).map(move |index| Part { section, index })
        })
        .filter(|part| loaded.game.origins.contains_key(part))
        .collect()
}

/// The items not in `kept`, as parts to drop.
pub(super) fn complement(items: &[Part], kept: &[usize]) -> BTreeSet<Part> {
    items
        .iter()
        .enumerate()
        .filter(|(i, _)| !kept.contains(i))
        .map(|(_, p)| *p)
        .collect()
}

/// `part` as the file has it, with what dropping it from its core gives; the file's verdict
/// without it is filled in by [`Deletions`].
pub(super) fn line_of(loaded: &Loaded, part: Part, dropping: Dropping) -> CoreLine {
    let origin = loaded.game.origins.get(&part);
    CoreLine {
        section: section_name(loaded, part.section).to_string(),
        index: part.index,
        line: origin.map_or(0, |o| o.line),
        formula: origin.map(|o| o.text.clone()).unwrap_or_default(),
        dropping,
        dropping_from_file: FileVerdict::Unrealizable,
        another_conflict: Vec::new(),
        role: None,
        constrains_inputs: false,
        part,
    }
}

/// How a search's test relates to the file's verdict, and when a line's description names
/// another core of the search.
#[derive(Clone, Copy, PartialEq, Eq)]
pub(super) enum Naming {
    /// The test is "unrealizable": the search answers it for the file without a line, and
    /// names another core whenever it holds.
    Unrealizable,
    /// Another core is named whenever the test still holds without the line.
    Always,
    /// No other core is named (the search is not about the file).
    Never,
}

/// What deleting each line from the file gives, asked once per line of one search.
pub(super) struct Deletions {
    known: HashMap<Part, (FileVerdict, Vec<LineRef>)>,
}

impl Deletions {
    pub fn new() -> Self {
        Deletions {
            known: HashMap::new(),
        }
    }

    /// Fills in `dropping_from_file` and `another_conflict` of `lines`, the lines of `core`
    /// (indices into `items`, the items of `search`), in order. First the file without each
    /// line is judged; then, for each line without which the search's test still holds
    /// (when `naming` asks for it), another conflict is named ([`Self::name_others`]).
    #[allow(clippy::too_many_arguments)]
    pub fn describe(
        &mut self,
        loaded: &Loaded,
        trials: &RefCell<Trials<'_>>,
        search: &mut Search<'_, GameError>,
        items: &[Part],
        core: &[usize],
        naming: Naming,
        lines: &mut [CoreLine],
    ) -> Result<(), GameError> {
        let all: Vec<usize> = (0..items.len()).collect();
        let mut pending = Vec::new();
        for (&k, line) in core.iter().zip(lines.iter_mut()) {
            if let Some((verdict, another)) = self.known.get(&items[k]) {
                line.dropping_from_file = *verdict;
                line.another_conflict.clone_from(another);
                continue;
            }
            let others: BTreeSet<usize> = all.iter().copied().filter(|&i| i != k).collect();
            let fails = naming != Naming::Never && search.conflicts(&others)?;
            let verdict = if fails && naming == Naming::Unrealizable {
                FileVerdict::Unrealizable
            } else {
                trials
                    .borrow_mut()
                    .verdict_without(&BTreeSet::from([items[k]]))?
            };
            line.dropping_from_file = verdict;
            let named = fails
                && match naming {
                    Naming::Unrealizable | Naming::Always => true,
                    Naming::Never => false,
                };
            if named {
                pending.push(k);
            } else {
                self.known.insert(items[k], (verdict, Vec::new()));
            }
        }
        self.name_others(loaded, search, items, core, &pending, lines)
    }

    /// Names another conflict for each of `pending` (lines of `core`, indices into `items`,
    /// without each of which the search's test still holds): the smallest known conflicting
    /// set without the line, else the rest of `core` with what takes the place of as many of
    /// the pending lines at once as the test allows ([`Search::replacement`]: a conflict
    /// without all of them serves them all; failing that, each half of them is tried, down
    /// to single lines).
    fn name_others(
        &mut self,
        loaded: &Loaded,
        search: &mut Search<'_, GameError>,
        items: &[Part],
        core: &[usize],
        pending: &[usize],
        lines: &mut [CoreLine],
    ) -> Result<(), GameError> {
        let all: Vec<usize> = (0..items.len()).collect();
        let mut groups: Vec<Vec<usize>> = vec![pending.to_vec()];
        while let Some(group) = groups.pop() {
            let mut open = Vec::with_capacity(group.len());
            for k in group {
                if self.known.contains_key(&items[k]) {
                    continue;
                }
                let without: BTreeSet<usize> = all.iter().copied().filter(|&i| i != k).collect();
                match search.conflict_within(&without) {
                    Some(found) => self.name(loaded, items, core, k, &found, lines),
                    None => open.push(k),
                }
            }
            let group = open;
            if group.is_empty() {
                continue;
            }
            let left_out: BTreeSet<usize> = group.iter().copied().collect();
            let without: BTreeSet<usize> = all
                .iter()
                .copied()
                .filter(|i| !left_out.contains(i))
                .collect();
            if group.len() > 1 && !search.conflicts(&without)? {
                let (first, second) = group.split_at(group.len() / 2);
                groups.push(second.to_vec());
                groups.push(first.to_vec());
                continue;
            }
            let order = by_likeness(loaded, items, &group);
            let added = search.replacement(core, &left_out, &order)?;
            let found: Vec<usize> = core
                .iter()
                .copied()
                .filter(|i| !left_out.contains(i))
                .chain(added)
                .collect();
            for &k in &group {
                self.name(loaded, items, core, k, &found, lines);
            }
        }
        Ok(())
    }

    /// Records `found` (a core without item `k`) as the other conflict of `k`'s line.
    fn name(
        &mut self,
        loaded: &Loaded,
        items: &[Part],
        core: &[usize],
        k: usize,
        found: &[usize],
        lines: &mut [CoreLine],
    ) {
        let mut numbers: Vec<LineRef> = found
            .iter()
            .map(|&i| {
                let line = line_of(loaded, items[i], Dropping::Conflicting);
                LineRef {
                    line: line.line,
                    section: line.section,
                    index: line.index,
                }
            })
            .collect();
        numbers.sort();
        let Some(position) = core.iter().position(|&c| c == k) else {
            return;
        };
        let line = &mut lines[position];
        line.another_conflict.clone_from(&numbers);
        self.known
            .insert(items[k], (line.dropping_from_file, numbers));
    }
}

/// The indices of `items`, those whose formulas share the most variables with the formulas
/// of `group` first, then those written nearest them (a line that takes another's place in
/// a conflict usually speaks of what it spoke of, or is written beside it).
fn by_likeness(loaded: &Loaded, items: &[Part], group: &[usize]) -> Vec<usize> {
    let support = |part: Part| -> BTreeSet<usize> {
        let mut vars = BTreeSet::new();
        if let Some(f) = loaded.game.section(part.section).get(part.index) {
            variables(f, &mut vars, &mut HashSet::new());
        }
        vars
    };
    let line = |part: Part| loaded.game.origins.get(&part).map_or(0, |o| o.line);
    let wanted: BTreeSet<usize> = group.iter().flat_map(|&k| support(items[k])).collect();
    let near = |i: usize| {
        group
            .iter()
            .map(|&k| line(items[i]).abs_diff(line(items[k])))
            .min()
            .unwrap_or(0)
    };
    let mut order: Vec<(usize, usize, usize)> = (0..items.len())
        .map(|i| (support(items[i]).intersection(&wanted).count(), near(i), i))
        .collect();
    order.sort_by_key(|&(shared, distance, i)| (std::cmp::Reverse(shared), distance, i));
    order.into_iter().map(|(_, _, i)| i).collect()
}

/// The variables `f` reads, into `vars` (`seen`: the shared subformulas already visited, as
/// a slugs memory buffer shares them).
fn variables(f: &F, vars: &mut BTreeSet<usize>, seen: &mut HashSet<*const Formula>) {
    if !seen.insert(Arc::as_ptr(f)) {
        return;
    }
    match f.as_ref() {
        Formula::Const(_) => {}
        Formula::In { var, .. } => {
            vars.insert(*var);
        }
        Formula::Not(a) => variables(a, vars, seen),
        Formula::And(a, b) | Formula::Or(a, b) | Formula::Xor(a, b) | Formula::Iff(a, b) => {
            variables(a, vars, seen);
            variables(b, vars, seen);
        }
    }
}

/// The order a core is shown in: the lines whose deletion fixes the file first, then the
/// conflicting lines before those that keep the assumptions, then the lines that leave the
/// same other conflict together, each group in the file's order.
pub(super) fn sort(lines: &mut [CoreLine]) {
    lines.sort_by(|a, b| {
        (a.dropping_from_file, a.role, &a.another_conflict, a.line).cmp(&(
            b.dropping_from_file,
            b.role,
            &b.another_conflict,
            b.line,
        ))
    });
}
