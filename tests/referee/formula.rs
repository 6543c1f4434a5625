//! The referee's own formulas: AST, evaluator, printer and parser for the syntax of
//! docs/FORMAT.md "Formulas".
//!
//! Shares nothing with the engine: the generator builds these trees, prints them into TOML for
//! the engine, and the solver evaluates the very same trees.

/// A grid command.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Cmd {
    N,
    S,
    E,
    W,
    Stay,
}

impl Cmd {
    pub const ALL: [Cmd; 5] = [Cmd::N, Cmd::S, Cmd::E, Cmd::W, Cmd::Stay];

    pub fn name(self) -> &'static str {
        match self {
            Cmd::N => "N",
            Cmd::S => "S",
            Cmd::E => "E",
            Cmd::W => "W",
            Cmd::Stay => "stay",
        }
    }

    pub fn from_name(name: &str) -> Option<Cmd> {
        Cmd::ALL.into_iter().find(|c| c.name() == name)
    }

    /// (row, column) change of one step; rows grow downwards.
    pub fn delta(self) -> (i64, i64) {
        match self {
            Cmd::N => (-1, 0),
            Cmd::S => (1, 0),
            Cmd::E => (0, 1),
            Cmd::W => (0, -1),
            Cmd::Stay => (0, 0),
        }
    }
}

/// What a name denotes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Atom {
    /// Index into the task's inputs.
    Input(usize),
    /// Index into the task's regions.
    Region(usize),
    /// True iff this command moved the robot into its cell.
    Cmd(Cmd),
    /// 0-based row-major cell index (`x1` is 0).
    Cell(usize),
}

/// A formula. `Var(atom, true)` is a primed name; `Next(f)` is `(f)'` (no primes inside).
#[derive(Clone, Debug, PartialEq)]
pub enum Formula {
    Const(bool),
    Var(Atom, bool),
    Not(Box<Formula>),
    And(Box<Formula>, Box<Formula>),
    Or(Box<Formula>, Box<Formula>),
    Implies(Box<Formula>, Box<Formula>),
    Iff(Box<Formula>, Box<Formula>),
    Next(Box<Formula>),
}

/// One position `(x, u, y)`, with the regions of `y` precomputed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct State {
    /// Bit `i` is input `i`.
    pub inputs: u32,
    /// Bit `r` is set iff the cell is in region `r`.
    pub regions: u32,
    /// `None` at initial positions.
    pub cmd: Option<Cmd>,
    pub cell: usize,
}

pub fn var(a: Atom) -> Formula {
    Formula::Var(a, false)
}
pub fn primed(a: Atom) -> Formula {
    Formula::Var(a, true)
}
pub fn not(f: Formula) -> Formula {
    Formula::Not(Box::new(f))
}
pub fn and(a: Formula, b: Formula) -> Formula {
    Formula::And(Box::new(a), Box::new(b))
}
pub fn or(a: Formula, b: Formula) -> Formula {
    Formula::Or(Box::new(a), Box::new(b))
}
pub fn implies(a: Formula, b: Formula) -> Formula {
    Formula::Implies(Box::new(a), Box::new(b))
}
pub fn iff(a: Formula, b: Formula) -> Formula {
    Formula::Iff(Box::new(a), Box::new(b))
}
pub fn next(f: Formula) -> Formula {
    Formula::Next(Box::new(f))
}

fn atom_value(atom: Atom, s: &State) -> bool {
    match atom {
        Atom::Input(i) => s.inputs >> i & 1 == 1,
        Atom::Region(r) => s.regions >> r & 1 == 1,
        Atom::Cmd(c) => s.cmd == Some(c),
        Atom::Cell(k) => s.cell == k,
    }
}

impl Formula {
    /// Value on the transition `(cur, next)`; unprimed names read `cur`, primed ones `next`.
    pub fn eval(&self, cur: &State, nxt: &State) -> bool {
        match self {
            Formula::Const(b) => *b,
            Formula::Var(a, p) => atom_value(*a, if *p { nxt } else { cur }),
            Formula::Not(f) => !f.eval(cur, nxt),
            Formula::And(a, b) => a.eval(cur, nxt) && b.eval(cur, nxt),
            Formula::Or(a, b) => a.eval(cur, nxt) || b.eval(cur, nxt),
            Formula::Implies(a, b) => !a.eval(cur, nxt) || b.eval(cur, nxt),
            Formula::Iff(a, b) => a.eval(cur, nxt) == b.eval(cur, nxt),
            Formula::Next(f) => f.eval(nxt, nxt),
        }
    }

    /// Calls `visit(atom, primed)` for every name occurrence.
    pub fn visit(&self, primed_ctx: bool, visit: &mut dyn FnMut(Atom, bool)) {
        match self {
            Formula::Const(_) => {}
            Formula::Var(a, p) => visit(*a, *p || primed_ctx),
            Formula::Not(f) => f.visit(primed_ctx, visit),
            Formula::And(a, b)
            | Formula::Or(a, b)
            | Formula::Implies(a, b)
            | Formula::Iff(a, b) => {
                a.visit(primed_ctx, visit);
                b.visit(primed_ctx, visit);
            }
            Formula::Next(f) => f.visit(true, visit),
        }
    }

    /// True iff some name occurrence satisfies `pred(atom, primed)`.
    pub fn any_name(&self, pred: &dyn Fn(Atom, bool) -> bool) -> bool {
        let mut found = false;
        self.visit(false, &mut |a, p| found |= pred(a, p));
        found
    }

    fn has_prime_inside(&self) -> bool {
        match self {
            Formula::Const(_) => false,
            Formula::Var(_, p) => *p,
            Formula::Next(_) => true,
            Formula::Not(f) => f.has_prime_inside(),
            Formula::And(a, b)
            | Formula::Or(a, b)
            | Formula::Implies(a, b)
            | Formula::Iff(a, b) => a.has_prime_inside() || b.has_prime_inside(),
        }
    }

    /// No `Next` contains a prime (primes do not nest).
    pub fn primes_well_formed(&self) -> bool {
        match self {
            Formula::Const(_) | Formula::Var(..) => true,
            Formula::Next(f) => !f.has_prime_inside(),
            Formula::Not(f) => f.primes_well_formed(),
            Formula::And(a, b)
            | Formula::Or(a, b)
            | Formula::Implies(a, b)
            | Formula::Iff(a, b) => a.primes_well_formed() && b.primes_well_formed(),
        }
    }

    fn precedence(&self) -> u8 {
        match self {
            Formula::Iff(..) => 1,
            Formula::Implies(..) => 2,
            Formula::Or(..) => 3,
            Formula::And(..) => 4,
            Formula::Not(_) => 5,
            Formula::Const(_) | Formula::Var(..) | Formula::Next(_) => 6,
        }
    }

    /// Prints the formula. `full`: every binary operator below the top is parenthesised and a
    /// negated compound is parenthesised; otherwise only the parentheses the precedence rules
    /// (`'` > `!` > `&` > `|` > `->` right-assoc > `<->`) need, with `<->` never chained.
    pub fn render(&self, name: &dyn Fn(Atom) -> String, full: bool) -> String {
        let mut out = String::new();
        self.write(name, full, &mut out);
        out
    }

    fn write(&self, name: &dyn Fn(Atom) -> String, full: bool, out: &mut String) {
        let child = |f: &Formula, paren: bool, out: &mut String| {
            let paren = paren || (full && f.precedence() < 6);
            if paren {
                out.push('(');
            }
            f.write(name, full, out);
            if paren {
                out.push(')');
            }
        };
        match self {
            Formula::Const(b) => out.push_str(if *b { "true" } else { "false" }),
            Formula::Var(a, p) => {
                out.push_str(&name(*a));
                if *p {
                    out.push('\'');
                }
            }
            Formula::Next(f) => {
                out.push('(');
                f.write(name, full, out);
                out.push_str(")'");
            }
            Formula::Not(f) => {
                out.push('!');
                child(f, f.precedence() < 5, out);
            }
            Formula::And(a, b) => {
                child(a, a.precedence() < 4, out);
                out.push_str(" & ");
                child(b, b.precedence() <= 4, out);
            }
            Formula::Or(a, b) => {
                child(a, a.precedence() < 3, out);
                out.push_str(" | ");
                child(b, b.precedence() <= 3, out);
            }
            Formula::Implies(a, b) => {
                child(a, a.precedence() <= 2, out);
                out.push_str(" -> ");
                child(b, b.precedence() < 2, out);
            }
            Formula::Iff(a, b) => {
                child(a, a.precedence() <= 1, out);
                out.push_str(" <-> ");
                child(b, b.precedence() <= 1, out);
            }
        }
    }

    /// Parses docs/FORMAT.md "Formulas" syntax; `resolve` maps a name to its atom.
    pub fn parse(text: &str, resolve: &dyn Fn(&str) -> Option<Atom>) -> Result<Formula, String> {
        let tokens = lex(text)?;
        let mut p = Parser {
            tokens,
            pos: 0,
            resolve,
        };
        let f = p.iff()?;
        if p.pos != p.tokens.len() {
            return Err(format!("trailing input at token {} in {text:?}", p.pos));
        }
        if !f.primes_well_formed() {
            return Err(format!("nested primes in {text:?}"));
        }
        Ok(f)
    }
}

#[derive(Clone, Debug, PartialEq)]
enum Tok {
    Not,
    And,
    Or,
    Imp,
    Iff,
    LParen,
    RParen,
    Prime,
    Name(String),
}

fn lex(text: &str) -> Result<Vec<Tok>, String> {
    let chars: Vec<char> = text.chars().collect();
    let mut i = 0;
    let mut out = Vec::new();
    while i < chars.len() {
        let c = chars[i];
        let rest: String = chars[i..chars.len().min(i + 3)].iter().collect();
        if c.is_whitespace() {
            i += 1;
        } else if rest.starts_with("<->") {
            out.push(Tok::Iff);
            i += 3;
        } else if rest.starts_with("->") {
            out.push(Tok::Imp);
            i += 2;
        } else if c.is_ascii_alphanumeric() || c == '_' {
            let start = i;
            while i < chars.len() && (chars[i].is_ascii_alphanumeric() || chars[i] == '_') {
                i += 1;
            }
            out.push(Tok::Name(chars[start..i].iter().collect()));
        } else {
            out.push(match c {
                '!' => Tok::Not,
                '&' => Tok::And,
                '|' => Tok::Or,
                '(' => Tok::LParen,
                ')' => Tok::RParen,
                '\'' => Tok::Prime,
                _ => return Err(format!("unexpected {c:?} in {text:?}")),
            });
            i += 1;
        }
    }
    Ok(out)
}

struct Parser<'a> {
    tokens: Vec<Tok>,
    pos: usize,
    resolve: &'a dyn Fn(&str) -> Option<Atom>,
}

impl Parser<'_> {
    fn eat(&mut self, t: &Tok) -> bool {
        if self.tokens.get(self.pos) == Some(t) {
            self.pos += 1;
            true
        } else {
            false
        }
    }

    fn iff(&mut self) -> Result<Formula, String> {
        let mut f = self.implies()?;
        while self.eat(&Tok::Iff) {
            f = iff(f, self.implies()?);
        }
        Ok(f)
    }

    fn implies(&mut self) -> Result<Formula, String> {
        let f = self.or()?;
        if self.eat(&Tok::Imp) {
            return Ok(implies(f, self.implies()?));
        }
        Ok(f)
    }

    fn or(&mut self) -> Result<Formula, String> {
        let mut f = self.and()?;
        while self.eat(&Tok::Or) {
            f = or(f, self.and()?);
        }
        Ok(f)
    }

    fn and(&mut self) -> Result<Formula, String> {
        let mut f = self.unary()?;
        while self.eat(&Tok::And) {
            f = and(f, self.unary()?);
        }
        Ok(f)
    }

    fn unary(&mut self) -> Result<Formula, String> {
        if self.eat(&Tok::Not) {
            return Ok(not(self.unary()?));
        }
        let f = match self.tokens.get(self.pos).cloned() {
            Some(Tok::LParen) => {
                self.pos += 1;
                let f = self.iff()?;
                if !self.eat(&Tok::RParen) {
                    return Err(format!("expected ')' at token {}", self.pos));
                }
                if self.eat(&Tok::Prime) {
                    return Ok(next(f));
                }
                return Ok(f);
            }
            Some(Tok::Name(n)) if n == "true" || n == "false" => {
                self.pos += 1;
                Formula::Const(n == "true")
            }
            Some(Tok::Name(n)) => {
                self.pos += 1;
                let atom = (self.resolve)(&n).ok_or_else(|| format!("unknown name {n:?}"))?;
                Formula::Var(atom, self.eat(&Tok::Prime))
            }
            other => return Err(format!("unexpected {other:?} at token {}", self.pos)),
        };
        if let Formula::Const(_) = f
            && self.tokens.get(self.pos) == Some(&Tok::Prime)
        {
            return Err("a prime on a constant".to_string());
        }
        Ok(f)
    }
}

/// Every formula of `fs` holds on the step `cur → nxt`.
pub fn holds_all(fs: &[Formula], cur: &State, nxt: &State) -> bool {
    fs.iter().all(|f| f.eval(cur, nxt))
}

/// Bits of the goals that hold on the step; an empty list is the single goal `true`.
pub fn goal_bits(fs: &[Formula], cur: &State, nxt: &State) -> u32 {
    if fs.is_empty() {
        return 1;
    }
    fs.iter()
        .enumerate()
        .filter(|(_, f)| f.eval(cur, nxt))
        .fold(0, |acc, (i, _)| acc | 1 << i)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::fmt::Write as _;

    /// A compact debug string of all evaluation results over the given states.
    fn truth_table(f: &Formula, states: &[State]) -> String {
        let mut s = String::new();
        for a in states {
            for b in states {
                let _ = write!(s, "{}", u8::from(f.eval(a, b)));
            }
        }
        s
    }

    fn resolve(n: &str) -> Option<Atom> {
        match n {
            "a" => Some(Atom::Input(0)),
            "b" => Some(Atom::Input(1)),
            "r" => Some(Atom::Region(0)),
            "x3" => Some(Atom::Cell(2)),
            _ => Cmd::from_name(n).map(Atom::Cmd),
        }
    }

    fn name(a: Atom) -> String {
        match a {
            Atom::Input(0) => "a".into(),
            Atom::Input(_) => "b".into(),
            Atom::Region(_) => "r".into(),
            Atom::Cell(k) => format!("x{}", k + 1),
            Atom::Cmd(c) => c.name().into(),
        }
    }

    fn p(t: &str) -> Formula {
        Formula::parse(t, &resolve).unwrap()
    }

    fn states() -> Vec<State> {
        let mut v = Vec::new();
        for inputs in 0..4 {
            for (cell, regions) in [(2, 1), (0, 0)] {
                for cmd in [None, Some(Cmd::S)] {
                    v.push(State {
                        inputs,
                        regions,
                        cmd,
                        cell,
                    });
                }
            }
        }
        v
    }

    #[test]
    fn precedence_follows_the_spec() {
        let ia = var(Atom::Input(0));
        let ib = var(Atom::Input(1));
        let r = var(Atom::Region(0));
        assert_eq!(
            p("!a & b | r"),
            or(and(not(ia.clone()), ib.clone()), r.clone())
        );
        assert_eq!(
            p("a -> b -> r"),
            implies(ia.clone(), implies(ib.clone(), r.clone()))
        );
        assert_eq!(
            p("a | b <-> r & a"),
            iff(or(ia.clone(), ib.clone()), and(r.clone(), ia.clone()))
        );
        assert_eq!(p("!a'"), not(primed(Atom::Input(0))));
        assert_eq!(p("(a & r)'"), next(and(ia.clone(), r.clone())));
        assert_eq!(p("S & x3"), and(var(Atom::Cmd(Cmd::S)), var(Atom::Cell(2))));
        assert!(Formula::parse("(a')'", &resolve).is_err());
        assert!(Formula::parse("true'", &resolve).is_err());
        assert!(Formula::parse("zz", &resolve).is_err());
    }

    #[test]
    fn eval_reads_primes_from_the_next_state() {
        let cur = State {
            inputs: 0b01,
            regions: 1,
            cmd: None,
            cell: 2,
        };
        let nxt = State {
            inputs: 0b10,
            regions: 0,
            cmd: Some(Cmd::S),
            cell: 0,
        };
        assert!(p("a & !b & r & x3 & !S").eval(&cur, &nxt));
        assert!(p("!a' & b' & !r' & !x3' & S'").eval(&cur, &nxt));
        assert!(p("(!a & b & !r & S)'").eval(&cur, &nxt));
        assert!(p("(a -> b) <-> false").eval(&cur, &nxt));
    }

    /// Both printers must parse back to the same tree (the engine reads what they print).
    #[test]
    fn printers_round_trip() {
        let atoms = [
            Atom::Input(0),
            Atom::Input(1),
            Atom::Region(0),
            Atom::Cell(2),
            Atom::Cmd(Cmd::Stay),
        ];
        let mut seed = 0x9e37_79b9_7f4a_7c15_u64;
        let mut rnd = |n: u64| {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            seed % n
        };
        fn build(
            rnd: &mut dyn FnMut(u64) -> u64,
            atoms: &[Atom],
            depth: u32,
            in_next: bool,
        ) -> Formula {
            let k = if depth == 0 { rnd(3) } else { rnd(10) };
            match k {
                0 => Formula::Const(rnd(2) == 0),
                1 | 2 => Formula::Var(
                    atoms[rnd(atoms.len() as u64) as usize],
                    !in_next && rnd(2) == 0,
                ),
                3 => not(build(rnd, atoms, depth - 1, in_next)),
                4 => and(
                    build(rnd, atoms, depth - 1, in_next),
                    build(rnd, atoms, depth - 1, in_next),
                ),
                5 => or(
                    build(rnd, atoms, depth - 1, in_next),
                    build(rnd, atoms, depth - 1, in_next),
                ),
                6 => implies(
                    build(rnd, atoms, depth - 1, in_next),
                    build(rnd, atoms, depth - 1, in_next),
                ),
                7 => iff(
                    build(rnd, atoms, depth - 1, in_next),
                    build(rnd, atoms, depth - 1, in_next),
                ),
                8 if !in_next => next(build(rnd, atoms, depth - 1, true)),
                _ => not(not(build(rnd, atoms, depth - 1, in_next))),
            }
        }
        let st = states();
        for _ in 0..3000 {
            let f = build(&mut rnd, &atoms, 4, false);
            for full in [false, true] {
                let text = f.render(&name, full);
                let back =
                    Formula::parse(&text, &resolve).unwrap_or_else(|e| panic!("{text}: {e}"));
                assert_eq!(back, f, "{text}");
                assert_eq!(truth_table(&back, &st), truth_table(&f, &st));
            }
        }
    }
}
