//! Random small grid tasks as the referee's own struct, rendered to spec-file TOML text.

use std::collections::BTreeMap;
use std::fmt::Write as _;

use super::formula::{Atom, Cmd, Formula, and, iff, implies, next, not, or, primed, var};

/// xorshift64* with a splitmix64 seed; deterministic across platforms.
pub struct Rng(u64);

impl Rng {
    pub fn new(seed: u64) -> Self {
        let mut z = seed.wrapping_add(0x9e37_79b9_7f4a_7c15);
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^= z >> 31;
        Rng(z | 1)
    }

    pub fn next_u64(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }

    /// Uniform in `0..n` (n > 0).
    pub fn below(&mut self, n: usize) -> usize {
        ((self.next_u64() >> 11) % n as u64) as usize
    }

    /// True with probability `percent`/100.
    pub fn chance(&mut self, percent: u32) -> bool {
        self.below(100) < percent as usize
    }

    pub fn pick<T: Copy>(&mut self, items: &[T]) -> T {
        items[self.below(items.len())]
    }

    /// Index drawn with the given weights.
    pub fn weighted(&mut self, weights: &[u32]) -> usize {
        let total: u32 = weights.iter().sum();
        let mut r = self.below(total as usize) as u32;
        for (i, w) in weights.iter().enumerate() {
            if r < *w {
                return i;
            }
            r -= w;
        }
        unreachable!("r < total")
    }

    pub fn shuffle<T>(&mut self, items: &mut [T]) {
        for i in (1..items.len()).rev() {
            let j = self.below(i + 1);
            items.swap(i, j);
        }
    }
}

/// One player's formulas (each list is a conjunction; an empty liveness list is `true`).
#[derive(Clone, Debug, Default)]
pub struct Section {
    pub init: Vec<Formula>,
    pub safety: Vec<Formula>,
    pub liveness: Vec<Formula>,
}

/// How the TOML text is written (the meaning never depends on it).
#[derive(Clone, Copy, Debug, Default)]
pub struct Style {
    /// Print formulas with only the parentheses precedence needs.
    pub minimal_parens: bool,
    /// Write a one-formula init as a plain string instead of a list.
    pub init_as_string: bool,
    /// Leave out empty lists and `slip = 0`.
    pub omit_empty: bool,
}

/// A grid task (docs/FORMAT.md), the referee's own representation.
#[derive(Clone, Debug)]
pub struct Task {
    pub name: String,
    /// Rows top to bottom; `#` is an obstacle.
    pub map: Vec<Vec<char>>,
    /// Region name and the map characters that belong to it.
    pub regions: Vec<(String, Vec<char>)>,
    pub commands: Vec<Cmd>,
    pub slip: u32,
    /// Cell (0-based) -> allowed commands; cells not listed allow all.
    pub moves: BTreeMap<usize, Vec<Cmd>>,
    pub inputs: Vec<String>,
    pub env: Section,
    pub sys: Section,
    pub style: Style,
}

impl Task {
    /// A task without formulas; `regions` as (name, characters).
    pub fn new(
        map: &[&str],
        regions: &[(&str, &str)],
        commands: &[Cmd],
        slip: u32,
        inputs: &[&str],
    ) -> Task {
        Task {
            name: "hand-made".to_string(),
            map: map.iter().map(|r| r.chars().collect()).collect(),
            regions: regions
                .iter()
                .map(|(n, c)| ((*n).to_string(), c.chars().collect()))
                .collect(),
            commands: commands.to_vec(),
            slip,
            moves: BTreeMap::new(),
            inputs: inputs.iter().map(|s| (*s).to_string()).collect(),
            env: Section::default(),
            sys: Section::default(),
            style: Style::default(),
        }
    }

    pub fn rows(&self) -> usize {
        self.map.len()
    }

    pub fn cols(&self) -> usize {
        self.map[0].len()
    }

    pub fn cells(&self) -> usize {
        self.rows() * self.cols()
    }

    pub fn char_at(&self, k: usize) -> char {
        self.map[k / self.cols()][k % self.cols()]
    }

    pub fn is_free(&self, k: usize) -> bool {
        self.char_at(k) != '#'
    }

    pub fn free_cells(&self) -> Vec<usize> {
        (0..self.cells()).filter(|&k| self.is_free(k)).collect()
    }

    /// Bit `r` set iff cell `k` is in region `r`.
    pub fn region_mask(&self, k: usize) -> u32 {
        let c = self.char_at(k);
        let mut m = 0;
        for (r, (_, chars)) in self.regions.iter().enumerate() {
            if chars.contains(&c) {
                m |= 1 << r;
            }
        }
        m
    }

    pub fn atom_name(&self, a: Atom) -> String {
        match a {
            Atom::Input(i) => self.inputs[i].clone(),
            Atom::Region(r) => self.regions[r].0.clone(),
            Atom::Cmd(c) => c.name().to_string(),
            Atom::Cell(k) => format!("x{}", k + 1),
        }
    }

    pub fn resolve(&self, name: &str) -> Option<Atom> {
        if let Some(i) = self.inputs.iter().position(|n| n == name) {
            return Some(Atom::Input(i));
        }
        if let Some(r) = self.regions.iter().position(|(n, _)| n == name) {
            return Some(Atom::Region(r));
        }
        if let Some(c) = Cmd::from_name(name) {
            return Some(Atom::Cmd(c));
        }
        let k: usize = name.strip_prefix('x')?.parse().ok()?;
        (1..=self.cells()).contains(&k).then(|| Atom::Cell(k - 1))
    }

    /// Parses a formula over this task's names (hand-made tests).
    pub fn f(&self, text: &str) -> Formula {
        Formula::parse(text, &|n| self.resolve(n)).unwrap_or_else(|e| panic!("{text}: {e}"))
    }

    /// Panics unless every formula obeys docs/SEMANTICS.md §3's section rules, so the solver never
    /// evaluates a name that is not defined where it is read.
    pub fn validate(&self) {
        let no_primes = |f: &Formula| !f.any_name(&|_, p| p);
        for f in self.env.init.iter().chain(&self.sys.init) {
            assert!(no_primes(f), "init with a prime");
            assert!(
                !f.any_name(&|a, _| matches!(a, Atom::Cmd(_))),
                "init with a command"
            );
        }
        for f in &self.env.safety {
            assert!(
                !f.any_name(&|a, p| p && !matches!(a, Atom::Input(_))),
                "env safety primes a non-input"
            );
        }
        let all = [&self.env, &self.sys];
        for s in all {
            for f in s.init.iter().chain(&s.safety).chain(&s.liveness) {
                assert!(f.primes_well_formed());
            }
        }
    }

    fn text(&self, f: &Formula) -> String {
        f.render(&|a| self.atom_name(a), !self.style.minimal_parens)
    }

    fn list(&self, fs: &[Formula]) -> String {
        let items: Vec<String> = fs.iter().map(|f| format!("\"{}\"", self.text(f))).collect();
        format!("[{}]", items.join(", "))
    }

    fn write_section(&self, out: &mut String, title: &str, s: &Section, inputs: bool) {
        let _ = writeln!(out, "\n[{title}]");
        if inputs {
            let names: Vec<String> = self.inputs.iter().map(|n| format!("\"{n}\"")).collect();
            let _ = writeln!(out, "inputs = [{}]", names.join(", "));
        }
        if s.init.len() == 1 && self.style.init_as_string {
            let _ = writeln!(out, "init = \"{}\"", self.text(&s.init[0]));
        } else if !(s.init.is_empty() && self.style.omit_empty) {
            let _ = writeln!(out, "init = {}", self.list(&s.init));
        }
        for (key, fs) in [("safety", &s.safety), ("liveness", &s.liveness)] {
            if !(fs.is_empty() && self.style.omit_empty) {
                let _ = writeln!(out, "{key} = {}", self.list(fs));
            }
        }
    }

    /// The spec file text (docs/FORMAT.md).
    pub fn to_toml(&self) -> String {
        let mut out = String::new();
        let _ = writeln!(out, "name = \"{}\"", self.name);
        let _ = writeln!(out, "\n[workspace]\ncell = 1.0\nmap = [");
        for row in &self.map {
            let _ = writeln!(out, "  \"{}\",", row.iter().collect::<String>());
        }
        let regions: Vec<String> = self
            .regions
            .iter()
            .map(|(n, c)| format!("{n} = \"{}\"", c.iter().collect::<String>()))
            .collect();
        let _ = writeln!(out, "]\nregions = {{ {} }}", regions.join(", "));
        let commands: Vec<String> = self
            .commands
            .iter()
            .map(|c| format!("\"{}\"", c.name()))
            .collect();
        let _ = writeln!(
            out,
            "\n[robot]\nmodel = \"grid\"\ncommands = [{}]",
            commands.join(", ")
        );
        if !(self.slip == 0 && self.style.omit_empty) {
            let _ = writeln!(out, "slip = {}", self.slip);
        }
        if !self.moves.is_empty() {
            let _ = writeln!(out, "\n[robot.moves]");
            for (k, cmds) in &self.moves {
                let names: Vec<String> = cmds.iter().map(|c| format!("\"{}\"", c.name())).collect();
                let _ = writeln!(out, "x{} = [{}]", k + 1, names.join(", "));
            }
        }
        self.write_section(&mut out, "env", &self.env, true);
        self.write_section(&mut out, "sys", &self.sys, false);
        out
    }
}

/// Draws formulas for one task.
struct Draw<'a> {
    rng: &'a mut Rng,
    inputs: usize,
    regions: usize,
    free: Vec<usize>,
    commands: Vec<Cmd>,
    slip: u32,
}

impl Draw<'_> {
    fn input(&mut self) -> Atom {
        Atom::Input(self.rng.below(self.inputs))
    }

    /// A region (mostly) or a free cell.
    fn place(&mut self) -> Atom {
        if self.rng.chance(70) {
            Atom::Region(self.rng.below(self.regions))
        } else {
            Atom::Cell(self.rng.pick(&self.free))
        }
    }

    fn cmd(&mut self) -> Atom {
        Atom::Cmd(self.rng.pick(&self.commands))
    }

    fn maybe_not(&mut self, f: Formula, percent: u32) -> Formula {
        if self.rng.chance(percent) { not(f) } else { f }
    }

    /// A condition on the current position: a place, a command, an input or a conjunction.
    fn current(&mut self, with_cmd: bool) -> Formula {
        match self.rng.weighted(&[4, 2, 2, 2]) {
            0 => var(self.place()),
            1 if with_cmd => and(var(self.place()), var(self.cmd())),
            2 if with_cmd => var(self.cmd()),
            3 => {
                let i = var(self.input());
                self.maybe_not(i, 40)
            }
            _ => var(self.place()),
        }
    }

    /// A random formula of the given depth; `leaf` draws the names.
    fn random(&mut self, depth: u32, leaf: &dyn Fn(&mut Self) -> Formula) -> Formula {
        if depth == 0 || self.rng.chance(25) {
            if self.rng.chance(3) {
                return Formula::Const(self.rng.chance(50));
            }
            return leaf(self);
        }
        let d = depth - 1;
        match self.rng.weighted(&[30, 30, 20, 8, 12]) {
            0 => and(self.random(d, leaf), self.random(d, leaf)),
            1 => or(self.random(d, leaf), self.random(d, leaf)),
            2 => implies(self.random(d, leaf), self.random(d, leaf)),
            3 => iff(self.random(d, leaf), self.random(d, leaf)),
            _ => not(self.random(d, leaf)),
        }
    }

    /// Names of init formulas: inputs and places, unprimed.
    fn init_leaf(&mut self) -> Formula {
        if self.rng.chance(40) {
            var(self.input())
        } else {
            var(self.place())
        }
    }

    /// Names of env safety: primed inputs or anything current.
    fn env_safety_leaf(&mut self) -> Formula {
        if self.rng.chance(50) {
            primed(self.input())
        } else {
            match self.rng.below(3) {
                0 => var(self.input()),
                1 => var(self.place()),
                _ => var(self.cmd()),
            }
        }
    }

    /// Names of sys safety and liveness: anything, primed or not, or a small `(...)'`.
    fn any_leaf(&mut self) -> Formula {
        let atom = match self.rng.weighted(&[3, 4, 2]) {
            0 => self.input(),
            1 => self.place(),
            _ => self.cmd(),
        };
        match self.rng.weighted(&[45, 45, 10]) {
            0 => var(atom),
            1 => primed(atom),
            _ => {
                let other = var(self.place());
                next(and(self.maybe_not(var(atom), 40), other))
            }
        }
    }

    fn env_init(&mut self) -> Vec<Formula> {
        match self.rng.weighted(&[50, 25, 8, 10, 7]) {
            0 => vec![],
            1 => {
                let i = var(self.input());
                vec![self.maybe_not(i, 60)]
            }
            2 => vec![var(self.place())],
            3 => {
                let place = var(self.place());
                vec![not(var(self.input())), self.maybe_not(place, 30)]
            }
            _ => vec![self.random(2, &Self::init_leaf)],
        }
    }

    fn sys_init(&mut self) -> Vec<Formula> {
        match self.rng.weighted(&[40, 25, 15, 10, 10]) {
            0 => vec![],
            1 => vec![var(self.place())],
            2 => vec![not(var(self.place()))],
            3 => vec![implies(var(self.input()), var(self.place()))],
            _ => vec![self.random(2, &Self::init_leaf)],
        }
    }

    fn env_safety(&mut self) -> Formula {
        let i = self.input();
        match self.rng.weighted(&[30, 15, 10, 10, 10, 5, 12, 5]) {
            7 => {
                // A primed parenthesised formula over inputs only.
                let j = self.input();
                let inner = or(var(i), self.maybe_not(var(j), 50));
                implies(self.current(true), self.maybe_not(next(inner), 50))
            }
            0 => implies(self.current(true), not(primed(i))),
            1 => implies(self.current(true), primed(i)),
            2 => {
                if self.rng.chance(50) {
                    implies(var(i), primed(i))
                } else {
                    implies(not(var(i)), not(primed(i)))
                }
            }
            3 => or(not(var(i)), not(primed(i))),
            4 if self.inputs == 2 => {
                let (a, b) = (primed(Atom::Input(0)), primed(Atom::Input(1)));
                match self.rng.below(3) {
                    0 => not(and(a, b)),
                    1 => implies(a, b),
                    _ => or(a, b),
                }
            }
            5 => not(and(var(self.place()), var(i))),
            _ => self.random(2, &Self::env_safety_leaf),
        }
    }

    fn sys_safety(&mut self) -> Formula {
        let i = self.input();
        match self.rng.weighted(&[35, 10, 8, 10, 10, 5, 12]) {
            0 => implies(primed(i), not(primed(self.place()))),
            1 => not(primed(self.place())),
            2 => {
                if self.rng.chance(70) {
                    implies(var(i), not(primed(self.cmd())))
                } else {
                    implies(primed(i), primed(self.cmd()))
                }
            }
            3 => implies(var(self.place()), not(primed(self.cmd()))),
            4 => implies(primed(self.place()), self.maybe_not(primed(i), 50)),
            5 => not(next(and(var(i), var(self.place())))),
            _ => self.random(2, &Self::any_leaf),
        }
    }

    fn env_liveness(&mut self) -> Formula {
        let i = self.input();
        // Without stay and with slip the abstraction may push the robot into a place for the
        // environment (Pre^c's ∃y'): ask for that more often.
        let pushed = self.slip > 0 && !self.commands.contains(&Cmd::Stay);
        let place = if pushed { 40 } else { 5 };
        match self.rng.weighted(&[40, 20, place, 12, 5, 12, 8]) {
            6 => {
                // A transition: the input falls (or rises).
                let rise = self.rng.chance(30);
                and(
                    self.maybe_not(var(i), if rise { 100 } else { 0 }),
                    self.maybe_not(primed(i), if rise { 0 } else { 100 }),
                )
            }
            0 => self.maybe_not(var(i), 60),
            1 => self.maybe_not(primed(i), 60),
            2 => var(self.place()),
            3 => implies(var(self.place()), self.maybe_not(primed(i), 50)),
            4 => implies(var(self.cmd()), primed(i)),
            _ => self.random(2, &Self::any_leaf),
        }
    }

    fn sys_liveness(&mut self) -> Formula {
        match self.rng.weighted(&[44, 10, 15, 10, 5, 12, 12]) {
            6 => {
                // A transition: enter or leave a place, or answer an input with a move.
                let p = self.place();
                match self.rng.below(3) {
                    0 => and(not(var(p)), primed(p)),
                    1 => and(var(p), not(primed(p))),
                    _ => implies(var(self.input()), primed(p)),
                }
            }
            0 => var(self.place()),
            1 => primed(self.place()),
            2 => {
                let i = var(self.input());
                or(self.maybe_not(i, 50), var(self.place()))
            }
            3 => {
                let i = var(self.input());
                next(and(var(self.place()), self.maybe_not(i, 60)))
            }
            4 => var(self.cmd()),
            _ => self.random(2, &Self::any_leaf),
        }
    }
}

impl Draw<'_> {
    /// The paper's pattern, where the environment's liveness is what the system needs: a goal
    /// region the robot may not enter while an input is on, and an assumption that the input
    /// is off infinitely often.
    fn couple(&mut self, task: &mut Task) {
        let i = self.input();
        let p = Atom::Region(self.rng.below(self.regions));
        let cur_i = self.rng.chance(20);
        let safety = match self.rng.weighted(&[55, 25, 20]) {
            1 if self.commands.contains(&Cmd::Stay) => {
                implies(primed(i), primed(Atom::Cmd(Cmd::Stay)))
            }
            2 => implies(var(i), not(primed(p))),
            _ if cur_i => implies(var(i), not(primed(p))),
            _ => implies(primed(i), not(primed(p))),
        };
        let liveness = match self.rng.weighted(&[60, 20, 20]) {
            0 => not(var(i)),
            1 => not(primed(i)),
            _ => or(not(var(i)), var(p)),
        };
        task.sys.liveness.truncate(2);
        task.sys.liveness.insert(0, var(p));
        task.sys.safety.truncate(1);
        task.sys.safety.push(safety);
        task.env.liveness.truncate(1);
        task.env.liveness.push(liveness);
        if self.rng.chance(40) {
            task.env.safety.truncate(1);
            task.env.safety.push(implies(var(p), not(primed(i))));
        }
    }
}

/// A task whose verdict is the value of one deep formula, printed with minimal parentheses,
/// at one pinned position: env init fixes every input and the cell, sys init is the formula,
/// and the robot can always stay. Realizable iff the formula holds there; never vacuous.
fn precedence_probe(mut task: Task, rng: &mut Rng) -> Task {
    if !task.commands.contains(&Cmd::Stay) {
        task.commands.push(Cmd::Stay);
    }
    task.moves.clear();
    task.style.minimal_parens = rng.chance(90);
    let free = task.free_cells();
    let mut d = Draw {
        rng,
        inputs: task.inputs.len(),
        regions: task.regions.len(),
        free: free.clone(),
        commands: task.commands.clone(),
        slip: task.slip,
    };
    let mut pin: Vec<Formula> = (0..task.inputs.len())
        .map(|i| {
            let v = var(Atom::Input(i));
            d.maybe_not(v, 50)
        })
        .collect();
    pin.push(var(Atom::Cell(d.rng.pick(&free))));
    task.env.init = pin;
    task.sys.init = vec![d.random(4, &Draw::init_leaf)];
    task.sys.liveness = vec![Formula::Const(true)];
    task.validate();
    task
}

const INPUT_NAMES: [&str; 2] = ["sen", "door"];
const REGION_CHARS: [char; 3] = ['A', 'B', 'C'];

/// Map rows, and regions as (name, characters).
type World = (Vec<Vec<char>>, Vec<(String, Vec<char>)>);

/// The map and regions of a random task: at least two free cells, and every character of a
/// region occurs in the map.
fn random_world(rng: &mut Rng) -> World {
    loop {
        let (rows, cols) = loop {
            let (r, c) = (1 + rng.below(5), 1 + rng.below(5));
            if r * c >= 2 {
                break (r, c);
            }
        };
        let nregions = 1 + rng.weighted(&[40, 40, 20]);
        let obstacle = rng.pick(&[0, 5, 10, 20]);
        let mut map = vec![vec!['.'; cols]; rows];
        for row in &mut map {
            for ch in row.iter_mut() {
                if rng.chance(obstacle) {
                    *ch = '#';
                } else if rng.chance(45) {
                    *ch = REGION_CHARS[rng.below(nregions)];
                }
            }
        }
        // Every character of a region must occur in the map (the parser insists).
        let present = |c: char| map.iter().flatten().any(|&m| m == c);
        let regions: Vec<(String, Vec<char>)> = (0..nregions)
            .map(|r| {
                let mut chars = vec![REGION_CHARS[r]];
                let extra = if rng.chance(12) {
                    '.'
                } else if rng.chance(10) {
                    REGION_CHARS[rng.below(3)]
                } else {
                    chars[0]
                };
                if !chars.contains(&extra) && present(extra) {
                    chars.push(extra);
                }
                (format!("r{}", r + 1), chars)
            })
            .collect();
        let free = map.iter().flatten().filter(|&&c| c != '#').count();
        let covered = regions.iter().all(|(_, cs)| cs.iter().all(|&c| present(c)));
        if free >= 2 && covered {
            return (map, regions);
        }
    }
}

/// A random task, fully determined by `seed`.
pub fn random_task(seed: u64) -> Task {
    let mut rng = Rng::new(seed);
    let (map, regions) = random_world(&mut rng);
    let mut commands: Vec<Cmd> = [Cmd::N, Cmd::S, Cmd::E, Cmd::W]
        .into_iter()
        .filter(|_| rng.chance(88))
        .collect();
    if rng.chance(75) || commands.is_empty() {
        commands.push(Cmd::Stay);
    }
    rng.shuffle(&mut commands);
    let slip = rng.weighted(&[65, 28, 7]) as u32;
    let inputs: Vec<String> = INPUT_NAMES[..1 + rng.below(2)]
        .iter()
        .map(|s| (*s).to_string())
        .collect();
    let mut task = Task {
        name: format!("generated-{seed}"),
        map,
        regions,
        commands: commands.clone(),
        slip,
        moves: BTreeMap::new(),
        inputs,
        env: Section::default(),
        sys: Section::default(),
        style: Style {
            minimal_parens: rng.chance(15),
            init_as_string: rng.chance(30),
            omit_empty: rng.chance(50),
        },
    };
    let free = task.free_cells();
    if rng.chance(35) {
        for &k in &free {
            if rng.chance(35) {
                let mut allowed: Vec<Cmd> = commands
                    .iter()
                    .copied()
                    .filter(|_| rng.chance(60))
                    .collect();
                if allowed.is_empty() {
                    allowed.push(rng.pick(&commands));
                }
                task.moves.insert(k, allowed);
            }
        }
    }
    if rng.chance(8) {
        return precedence_probe(task, &mut rng);
    }
    let mut d = Draw {
        rng: &mut rng,
        inputs: task.inputs.len(),
        regions: task.regions.len(),
        free,
        commands,
        slip,
    };
    task.env.init = d.env_init();
    task.sys.init = d.sys_init();
    let n = d.rng.weighted(&[25, 45, 30]);
    task.env.safety = (0..n).map(|_| d.env_safety()).collect();
    let n = d.rng.weighted(&[40, 42, 18]);
    task.sys.safety = (0..n).map(|_| d.sys_safety()).collect();
    let n = d.rng.weighted(&[40, 40, 20]);
    task.env.liveness = (0..n).map(|_| d.env_liveness()).collect();
    let n = 1 + d.rng.weighted(&[62, 30, 8]);
    task.sys.liveness = (0..n).map(|_| d.sys_liveness()).collect();
    if d.rng.chance(30) {
        d.couple(&mut task);
    }
    task.validate();
    task
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn generated_toml_is_valid_toml_with_the_task_in_it() {
        for seed in 0..200 {
            let t = random_task(seed);
            let text = t.to_toml();
            let table: toml::Table =
                toml::from_str(&text).unwrap_or_else(|e| panic!("{e}\n{text}"));
            let map = table["workspace"]["map"].as_array().unwrap();
            assert_eq!(map.len(), t.rows());
            let sys = table["sys"].as_table().unwrap();
            let live = sys["liveness"].as_array().unwrap();
            assert_eq!(live.len(), t.sys.liveness.len());
            // The printed formulas parse back (with the referee's parser) to the same trees.
            for (f, s) in t.sys.liveness.iter().zip(live) {
                assert_eq!(&t.f(s.as_str().unwrap()), f);
            }
        }
    }

    #[test]
    fn generation_is_deterministic() {
        assert_eq!(random_task(7).to_toml(), random_task(7).to_toml());
        assert_ne!(random_task(7).to_toml(), random_task(8).to_toml());
    }
}
