//! The formula language (docs/FORMAT.md, "Formulas"): lexer and an iterative precedence parser.
//!
//! Precedence from tightest: postfix `'`, `!`, `&`, `|`, `->`, `<->`. `&`, `|` and `<->` are
//! left-associative (`a <-> b <-> c` is `(a <-> b) <-> c`), `->` is right-associative. The
//! parser keeps its own stacks instead of recursing, and the tree it builds is at most
//! [`MAX_DEPTH`] nodes deep, so no input can overflow the stack here or in later passes. A flat
//! run of `&` or of `|` (`x1 | x2 | … | x5000`, as a revision or a generated task writes) is
//! associative: it is built as a balanced tree, so it costs the depth of its logarithm, not
//! of its length; only nesting (parentheses, `!`, `->`, `<->`, mixed operators) counts.

use std::ops::Range;

/// Why a next cannot be nested.
const ONE_STEP_AHEAD: &str = "a formula may look only one step ahead";

use super::ast::{Expr, Span, Symbol};
use super::report::{Diagnostic, clip};
use super::value::Origin;

/// The deepest formula tree accepted (also bounds open parentheses and `!` chains).
pub const MAX_DEPTH: usize = 256;

/// The hint for LTL's temporal operators, which a GR(1) section's entries already imply.
pub(crate) const LTL_OPERATORS: &str = "temporal operators are not written: each liveness entry already means `G F` (always eventually, `[]<>`), each safety entry `G` (always, `[]`), and next is a postfix `'` (`r2'`)";

const OPERATORS: &str = "`!`, `&`, `|`, `->`, `<->`, `(`, `)`, `'`";

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Tok<'a> {
    Not,
    Bin(BinOp),
    LParen,
    RParen,
    Prime,
    Name(&'a str),
    /// `near(region, metres)`: the region's name, its byte range, and the distance in mm.
    Near(&'a str, (usize, usize), u32),
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum BinOp {
    And,
    Or,
    Implies,
    Iff,
}

impl BinOp {
    fn precedence(self) -> u8 {
        match self {
            BinOp::Iff => 1,
            BinOp::Implies => 2,
            BinOp::Or => 3,
            BinOp::And => 4,
        }
    }

    fn symbol(self) -> &'static str {
        match self {
            BinOp::And => "&",
            BinOp::Or => "|",
            BinOp::Implies => "->",
            BinOp::Iff => "<->",
        }
    }
}

fn describe(tok: Tok<'_>) -> String {
    match tok {
        Tok::Not => "`!`".into(),
        Tok::Bin(op) => format!("`{}`", op.symbol()),
        Tok::LParen => "`(`".into(),
        Tok::RParen => "`)`".into(),
        Tok::Prime => "`'`".into(),
        Tok::Name(name) => format!("`{}`", clip(name)),
        Tok::Near(name, _, mm) => format!("`near({}, {})`", clip(name), f64::from(mm) / 1000.0),
    }
}

struct Lexer<'a> {
    text: &'a str,
    pos: usize,
}

impl<'a> Lexer<'a> {
    /// The next token and its byte range in the formula, `None` at the end.
    fn next(&mut self, origin: &Origin) -> Result<Option<(Tok<'a>, Range<usize>)>, Diagnostic> {
        let bytes = self.text.as_bytes();
        while self.pos < bytes.len() && bytes[self.pos].is_ascii_whitespace() {
            self.pos += 1;
        }
        let start = self.pos;
        let Some(&b) = bytes.get(start) else {
            return Ok(None);
        };
        let (tok, len) = match b {
            b'!' => (Tok::Not, 1),
            b'&' => (Tok::Bin(BinOp::And), 1),
            b'|' => (Tok::Bin(BinOp::Or), 1),
            b'(' => (Tok::LParen, 1),
            b')' => (Tok::RParen, 1),
            b'\'' => (Tok::Prime, 1),
            b'-' if bytes.get(start + 1) == Some(&b'>') => (Tok::Bin(BinOp::Implies), 2),
            b'<' if bytes.get(start + 1) == Some(&b'-') && bytes.get(start + 2) == Some(&b'>') => {
                (Tok::Bin(BinOp::Iff), 3)
            }
            b if b.is_ascii_alphabetic() || b == b'_' => {
                let len = bytes[start..]
                    .iter()
                    .take_while(|c| c.is_ascii_alphanumeric() || **c == b'_')
                    .count();
                let name = &self.text[start..start + len];
                if name == "near" && self.text[start + len..].trim_start().starts_with('(') {
                    return self.near(start, start + len, origin).map(Some);
                }
                (Tok::Name(name), len)
            }
            _ => return Err(self.unexpected(start, origin)),
        };
        self.pos = start + len;
        Ok(Some((tok, start..start + len)))
    }

    /// `near(region, metres)` from `start`; `after` is just past `near`.
    fn near(
        &mut self,
        start: usize,
        after: usize,
        origin: &Origin,
    ) -> Result<(Tok<'a>, Range<usize>), Diagnostic> {
        let text = self.text;
        let bytes = text.as_bytes();
        let skip = |mut i: usize| {
            while i < bytes.len() && bytes[i].is_ascii_whitespace() {
                i += 1;
            }
            i
        };
        let usage = "write `near(region, metres)`, e.g. `near(station_1, 1.3)`";
        let fail = |at: usize, what: &str| {
            let end = (at + 1).min(text.len()).max(at);
            Diagnostic::new(origin.span(at..end), what.to_string()).note(usage)
        };
        let mut i = skip(after) + 1; // past `(`
        i = skip(i);
        let name_start = i;
        while i < bytes.len() && (bytes[i].is_ascii_alphanumeric() || bytes[i] == b'_') {
            i += 1;
        }
        if i == name_start {
            return Err(fail(name_start, "expected a region name after `near(`"));
        }
        let name_range = name_start..i;
        i = skip(i);
        if bytes.get(i) != Some(&b',') {
            return Err(fail(i, "expected `,` after the region name in `near(...)`"));
        }
        i = skip(i + 1);
        let number_start = i;
        while i < bytes.len() && (bytes[i].is_ascii_digit() || bytes[i] == b'.') {
            i += 1;
        }
        let metres: Option<f64> = text[number_start..i].parse().ok();
        let Some(metres) = metres.filter(|m| m.is_finite() && *m >= 0.0 && *m <= 1.0e6) else {
            return Err(fail(
                number_start,
                "expected a distance in metres in `near(...)`",
            ));
        };
        i = skip(i);
        if bytes.get(i) != Some(&b')') {
            return Err(fail(i, "expected `)` to close `near(...)`"));
        }
        self.pos = i + 1;
        let millimetres = (metres * 1000.0).round() as u32;
        Ok((
            Tok::Near(
                &text[name_range.clone()],
                (name_range.start, name_range.end),
                millimetres,
            ),
            start..i + 1,
        ))
    }

    fn unexpected(&self, start: usize, origin: &Origin) -> Diagnostic {
        let c = self.text[start..].chars().next().unwrap_or(' ');
        let d = Diagnostic::new(
            origin.span(start..start + c.len_utf8()),
            format!("unexpected character `{c}` in formula"),
        );
        let hint = match c {
            '-' => Some("implication is written `->`"),
            '<' if self.text[start..].starts_with("<>") => Some(LTL_OPERATORS),
            '[' if self.text[start..].starts_with("[]") => Some(LTL_OPERATORS),
            '<' => Some("equivalence is written `<->`"),
            '=' => Some("implication is written `->`, equivalence `<->`"),
            '~' => Some("negation is written `!`"),
            _ => None,
        };
        let d = match hint {
            Some(hint) => d.note(hint),
            None => d,
        };
        d.note(format!(
            "a formula has names, `true`, `false` and {OPERATORS}"
        ))
    }
}

/// What a following `'` would apply to.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Kind {
    Name,
    Group,
    Primed,
    Const,
    Compound,
}

struct Operand {
    /// The formula (a placeholder while `run` holds a flat run's operands).
    expr: Expr,
    /// The depth of the tree, balanced for a run.
    height: usize,
    /// A flat run of one associative operator (`&` or `|`) still being read: the operator
    /// and its operands with their heights, built into a balanced tree by [`Operand::settled`]
    /// once something else takes the operand.
    run: Option<(BinOp, Vec<(Expr, usize)>)>,
    /// Contains a primed name or a `(f)'`.
    primed: bool,
    kind: Kind,
    /// Byte range in the formula.
    range: Range<usize>,
}

enum Op {
    Not(Range<usize>),
    Bin(BinOp, Range<usize>),
    LParen(Range<usize>),
}

struct Parser<'o> {
    origin: &'o Origin,
    ops: Vec<Op>,
    operands: Vec<Operand>,
}

impl Operand {
    /// The operand with a pending run built into its balanced tree.
    fn settled(mut self) -> Operand {
        if let Some((op, items)) = self.run.take() {
            let (expr, height) = balanced(op, items);
            self.expr = expr;
            self.height = height;
        }
        self
    }
}

/// `a op b op c op …` as a balanced tree of `op` (an associative `&` or `|`), left to right
/// in the order written, and its depth.
fn balanced(op: BinOp, items: Vec<(Expr, usize)>) -> (Expr, usize) {
    let mut level = items;
    while level.len() > 1 {
        let mut next = Vec::with_capacity(level.len().div_ceil(2));
        let mut pairs = level.into_iter();
        while let Some((a, ha)) = pairs.next() {
            next.push(match pairs.next() {
                Some((b, hb)) => (binary(op, a, b), ha.max(hb) + 1),
                None => (a, ha),
            });
        }
        level = next;
    }
    level
        .pop()
        .unwrap_or((Expr::Const(op == BinOp::And, Span::default()), 1))
}

fn binary(op: BinOp, a: Expr, b: Expr) -> Expr {
    let (l, r) = (Box::new(a), Box::new(b));
    match op {
        BinOp::And => Expr::And(l, r),
        BinOp::Or => Expr::Or(l, r),
        BinOp::Implies => Expr::Implies(l, r),
        BinOp::Iff => Expr::Iff(l, r),
    }
}

/// The depth of a balanced tree over `count` operands of at most `deepest` depth.
fn run_height(deepest: usize, count: usize) -> usize {
    deepest + (usize::BITS - count.saturating_sub(1).leading_zeros()) as usize
}

fn too_deep(span: Span) -> Diagnostic {
    Diagnostic::new(
        span,
        format!("formula nested too deeply (more than {MAX_DEPTH} levels)"),
    )
    .note("split it into several formulas of the list (they are conjoined)")
}

impl Parser<'_> {
    fn push_op(&mut self, op: Op, range: Range<usize>) -> Result<(), Diagnostic> {
        if self.ops.len() >= MAX_DEPTH {
            return Err(too_deep(self.origin.span(range)));
        }
        self.ops.push(op);
        Ok(())
    }

    fn pop_operand(&mut self) -> Result<Operand, Diagnostic> {
        // Impossible by construction: every operator is pushed after (binary) or before
        // (unary) an operand, and reduction happens only in the after-operand state.
        self.operands
            .pop()
            .ok_or_else(|| Diagnostic::new(self.origin.span(0..0), "internal: operand stack empty"))
    }

    /// Applies the operator on top of the stack (which must not be a parenthesis).
    fn reduce(&mut self) -> Result<(), Diagnostic> {
        let (expr, height, primed, range, op_range) = match self.ops.pop() {
            Some(Op::Not(op_range)) => {
                let inner = self.pop_operand()?.settled();
                let range = op_range.start..inner.range.end;
                (
                    Expr::Not(Box::new(inner.expr)),
                    inner.height + 1,
                    inner.primed,
                    range,
                    op_range,
                )
            }
            Some(Op::Bin(op, op_range)) => {
                let right = self.pop_operand()?.settled();
                let left = self.pop_operand()?;
                if matches!(op, BinOp::And | BinOp::Or) {
                    return self.extend_run(op, left, right, op_range);
                }
                let left = left.settled();
                (
                    binary(op, left.expr, right.expr),
                    left.height.max(right.height) + 1,
                    left.primed || right.primed,
                    left.range.start..right.range.end,
                    op_range,
                )
            }
            Some(Op::LParen(_)) | None => {
                return Err(Diagnostic::new(
                    self.origin.span(0..0),
                    "internal: nothing to reduce",
                ));
            }
        };
        if height > MAX_DEPTH {
            return Err(too_deep(self.origin.span(op_range)));
        }
        self.operands.push(Operand {
            expr,
            height,
            run: None,
            primed,
            kind: Kind::Compound,
            range,
        });
        Ok(())
    }

    /// `left op right` for an associative `op`: `right` joins `left`'s run of `op` (a new
    /// run when `left` is anything else), with the depth of the balanced tree it will be.
    fn extend_run(
        &mut self,
        op: BinOp,
        left: Operand,
        right: Operand,
        op_range: Range<usize>,
    ) -> Result<(), Diagnostic> {
        let mut run = match left.run {
            Some((o, _)) if o == op => left,
            _ => {
                let left = left.settled();
                Operand {
                    run: Some((op, vec![(left.expr, left.height)])),
                    expr: Expr::Const(true, Span::default()),
                    ..left
                }
            }
        };
        let primed = run.primed || right.primed;
        let range = run.range.start..right.range.end;
        if let Some((_, items)) = &mut run.run {
            // The run's depth before this operand, without its logarithm, is its deepest
            // operand's: kept in `height` as the run grows (no rescan of the run).
            let deepest = run.height.saturating_sub(run_height(0, items.len()));
            items.push((right.expr, right.height));
            run.height = run_height(deepest.max(right.height), items.len());
        }
        if run.height > MAX_DEPTH {
            return Err(too_deep(self.origin.span(op_range)));
        }
        self.operands.push(Operand {
            primed,
            kind: Kind::Compound,
            range,
            ..run
        });
        Ok(())
    }

    fn prime(&mut self, range: Range<usize>) -> Result<(), Diagnostic> {
        let span = self.origin.span(range.clone());
        if let Some(top) = self.operands.pop() {
            self.operands.push(top.settled());
        }
        let Some(top) = self.operands.last_mut() else {
            return Err(Diagnostic::new(span, "internal: `'` without an operand"));
        };
        match top.kind {
            Kind::Name => {
                if let Expr::Name { primed, span, .. } = &mut top.expr {
                    *primed = true;
                    span.end = self.origin.span(range.clone()).end.max(span.end);
                }
                top.primed = true;
                top.kind = Kind::Primed;
                top.range.end = range.end;
                Ok(())
            }
            Kind::Group if top.primed => Err(Diagnostic::new(
                span,
                "nested next: this `(...)'` already contains a primed name",
            )
            .note(ONE_STEP_AHEAD)),
            Kind::Group => {
                let whole = top.range.start..range.end;
                let inner = std::mem::replace(&mut top.expr, Expr::Const(true, Span::default()));
                top.expr = Expr::Next(Box::new(inner), self.origin.span(whole.clone()));
                top.height += 1;
                top.primed = true;
                top.kind = Kind::Primed;
                top.range = whole;
                if top.height > MAX_DEPTH {
                    return Err(too_deep(span));
                }
                Ok(())
            }
            Kind::Primed => {
                Err(Diagnostic::new(span, "nested next: `'` applied twice").note(ONE_STEP_AHEAD))
            }
            Kind::Const | Kind::Compound => Err(Diagnostic::new(
                span,
                "`'` applies to a name or a parenthesised formula",
            )),
        }
    }
}

/// Parses one formula; `resolve` turns a name (and its file span) into a symbol.
pub(crate) fn parse(
    text: &str,
    origin: &Origin,
    resolve: &dyn Fn(&str, Span) -> Result<Symbol, Diagnostic>,
) -> Result<Expr, Diagnostic> {
    let mut lexer = Lexer { text, pos: 0 };
    let mut p = Parser {
        origin,
        ops: Vec::new(),
        operands: Vec::new(),
    };
    let mut expect_operand = true;
    let mut last: Option<Tok<'_>> = None;
    while let Some((tok, range)) = lexer.next(origin)? {
        let span = origin.span(range.clone());
        if expect_operand {
            match tok {
                Tok::Not => p.push_op(Op::Not(range.clone()), range)?,
                Tok::LParen => p.push_op(Op::LParen(range.clone()), range)?,
                Tok::Near(name, (from, to), millimetres) => {
                    let name_range = from..to;
                    let region = match resolve(name, origin.span(name_range.clone()))? {
                        Symbol::Region(r) => r,
                        _ => {
                            return Err(Diagnostic::new(
                                origin.span(name_range),
                                format!("`near(...)` needs a region; `{}` is not one", clip(name)),
                            ));
                        }
                    };
                    p.operands.push(Operand {
                        expr: Expr::Name {
                            symbol: Symbol::Near {
                                region,
                                millimetres,
                            },
                            primed: false,
                            span,
                        },
                        height: 1,
                        run: None,
                        primed: false,
                        kind: Kind::Name,
                        range,
                    });
                    expect_operand = false;
                }
                Tok::Name(name) => {
                    let (expr, kind) = match name {
                        "true" => (Expr::Const(true, span), Kind::Const),
                        "false" => (Expr::Const(false, span), Kind::Const),
                        _ => (
                            Expr::Name {
                                symbol: resolve(name, span)?,
                                primed: false,
                                span,
                            },
                            Kind::Name,
                        ),
                    };
                    p.operands.push(Operand {
                        expr,
                        height: 1,
                        run: None,
                        primed: false,
                        kind,
                        range,
                    });
                    expect_operand = false;
                }
                Tok::Bin(_) | Tok::RParen | Tok::Prime => {
                    let mut d = Diagnostic::new(
                        span,
                        format!("expected a formula, found {}", describe(tok)),
                    );
                    if let (Some(Tok::Bin(prev)), Tok::Bin(op)) = (last, tok)
                        && prev == op
                        && matches!(op, BinOp::And | BinOp::Or)
                    {
                        d = d.note(format!("write `{}`, not `{0}{0}`", op.symbol()));
                    }
                    return Err(d);
                }
            }
        } else {
            match tok {
                Tok::Prime => p.prime(range)?,
                Tok::Bin(op) => {
                    while let Some(top) = p.ops.last() {
                        let reduce = match top {
                            Op::Not(_) => true,
                            Op::Bin(t, _) => {
                                t.precedence() > op.precedence()
                                    || (t.precedence() == op.precedence() && op != BinOp::Implies)
                            }
                            Op::LParen(_) => false,
                        };
                        if !reduce {
                            break;
                        }
                        p.reduce()?;
                    }
                    p.push_op(Op::Bin(op, range.clone()), range)?;
                    expect_operand = true;
                }
                Tok::RParen => {
                    loop {
                        match p.ops.last() {
                            Some(Op::LParen(_)) => break,
                            Some(_) => p.reduce()?,
                            None => {
                                return Err(Diagnostic::new(span, "unmatched `)`"));
                            }
                        }
                    }
                    let Some(Op::LParen(open)) = p.ops.pop() else {
                        return Err(Diagnostic::new(span, "internal: lost `(`"));
                    };
                    let top = p.pop_operand()?;
                    p.operands.push(Operand {
                        kind: Kind::Group,
                        range: open.start..range.end,
                        ..top
                    });
                }
                Tok::Not | Tok::LParen | Tok::Name(_) | Tok::Near(..) => {
                    let d = Diagnostic::new(
                        span,
                        format!(
                            "expected an operator (`&`, `|`, `->`, `<->`) or `)`, found {}",
                            describe(tok)
                        ),
                    );
                    return Err(match tok {
                        Tok::Name("U" | "W" | "R") => d.note(
                            "until, weak until and release are not GR(1): a formula here is one step; write the goal as a liveness entry",
                        ),
                        _ => d,
                    });
                }
            }
        }
        last = Some(tok);
    }
    let end = origin.span(text.len()..text.len());
    if expect_operand {
        return Err(match last {
            None => Diagnostic::new(origin.content(text.len()), "empty formula")
                .note("write `true` for a formula that always holds, or remove the entry"),
            Some(tok) => Diagnostic::new(
                end,
                format!(
                    "unexpected end of formula: expected a formula after {}",
                    describe(tok)
                ),
            ),
        });
    }
    while let Some(top) = p.ops.last() {
        if let Op::LParen(open) = top {
            return Err(Diagnostic::new(origin.span(open.clone()), "unclosed `(`")
                .note("expected a matching `)` before the end of the formula"));
        }
        p.reduce()?;
    }
    match (p.operands.pop(), p.operands.is_empty()) {
        (Some(result), true) => Ok(result.settled().expr),
        _ => Err(Diagnostic::new(end, "internal: unbalanced formula")),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn origin(text: &str) -> Origin {
        // The formula stands alone as a literal string: `'text'`.
        let source = format!("'{text}'");
        Origin::of_string(&source, 0..source.len(), text)
    }

    fn names(name: &str, span: Span) -> Result<Symbol, Diagnostic> {
        match name.strip_prefix('i').and_then(|n| n.parse().ok()) {
            Some(i) => Ok(Symbol::Input(i)),
            None => Err(Diagnostic::new(span, format!("unknown name `{name}`"))),
        }
    }

    fn show(e: &Expr) -> String {
        match e {
            Expr::Const(b, _) => b.to_string(),
            Expr::Name {
                symbol: Symbol::Input(i),
                primed,
                ..
            } => {
                format!("i{i}{}", if *primed { "'" } else { "" })
            }
            Expr::Name { .. } => "?".into(),
            Expr::Not(a) => format!("!{}", show(a)),
            Expr::And(a, b) => format!("({} & {})", show(a), show(b)),
            Expr::Or(a, b) => format!("({} | {})", show(a), show(b)),
            Expr::Implies(a, b) => format!("({} -> {})", show(a), show(b)),
            Expr::Iff(a, b) => format!("({} <-> {})", show(a), show(b)),
            Expr::Next(a, _) => format!("X{}", show(a)),
        }
    }

    fn ok(text: &str) -> String {
        show(&parse(text, &origin(text), &names).unwrap())
    }

    fn err(text: &str) -> Diagnostic {
        parse(text, &origin(text), &names).unwrap_err()
    }

    #[test]
    fn precedence_and_associativity() {
        assert_eq!(ok("i1 | i2 & i3"), "(i1 | (i2 & i3))");
        assert_eq!(ok("!i1 & i2"), "(!i1 & i2)");
        assert_eq!(ok("!i1'"), "!i1'");
        assert_eq!(ok("i1 -> i2 -> i3"), "(i1 -> (i2 -> i3))");
        assert_eq!(ok("i1 <-> i2 <-> i3"), "((i1 <-> i2) <-> i3)");
        assert_eq!(ok("i1 & i2 & i3"), "((i1 & i2) & i3)");
        assert_eq!(ok("i1 | i2 -> i3 <-> i4"), "(((i1 | i2) -> i3) <-> i4)");
        assert_eq!(ok("(i1 & !i2)' | true"), "(X(i1 & !i2) | true)");
        assert_eq!(ok("!!(false)"), "!!false");
    }

    #[test]
    fn spans_are_in_the_file() {
        let e = parse("i1 & i22'", &origin("i1 & i22'"), &names).unwrap();
        let Expr::And(_, b) = e else { panic!() };
        assert!(matches!(
            *b,
            Expr::Name {
                span: Span { start: 6, end: 10 },
                primed: true,
                ..
            }
        ));
    }

    #[test]
    fn errors() {
        assert!(err("i1''").message.contains("nested next"));
        assert!(err("(i1')'").message.contains("nested next"));
        assert!(err("(i2 & (i3)')'").message.contains("nested next"));
        assert!(err("true'").message.contains("applies to a name"));
        assert_eq!(
            err("i1 & ").message,
            "unexpected end of formula: expected a formula after `&`"
        );
        assert_eq!(err("(i1").message, "unclosed `(`");
        assert_eq!(err("i1)").message, "unmatched `)`");
        assert_eq!(err("  ").message, "empty formula");
        assert!(err("i1 && i2").notes[0].contains("not `&&`"));
        assert!(err("i1 => i2").message.contains("unexpected character `=`"));
        assert!(err("i1 i2").message.contains("expected an operator"));
        assert!(err("[]<>i1").notes[0].contains("each liveness entry already means"));
        assert!(err("<>i1").notes[0].contains("each liveness entry already means"));
        assert!(err("i1 <- i2").notes[0].contains("`<->`"));
        assert!(err("i1 U i2").notes[0].contains("not GR(1)"));
        assert_eq!(err("i1 & bad").span, Span { start: 6, end: 9 });
        assert!(err("é").message.contains('é'));
    }

    #[test]
    fn depth_is_bounded() {
        let deep = format!("{}i1{}", "(".repeat(100_000), ")".repeat(100_000));
        assert!(err(&deep).message.contains("too deeply"));
        let nots = format!("{}i1", "!".repeat(100_000));
        assert!(err(&nots).message.contains("too deeply"));
        let implications = vec!["i1"; 300].join(" -> ");
        assert!(err(&implications).message.contains("too deeply"));
        let fine = vec!["i1"; 200].join(" -> ");
        assert!(parse(&fine, &origin(&fine), &names).is_ok());
    }

    /// The depth of `e`'s tree.
    fn depth(e: &Expr) -> usize {
        match e {
            Expr::Const(..) | Expr::Name { .. } => 1,
            Expr::Not(a) | Expr::Next(a, _) => 1 + depth(a),
            Expr::And(a, b) | Expr::Or(a, b) | Expr::Implies(a, b) | Expr::Iff(a, b) => {
                1 + depth(a).max(depth(b))
            }
        }
    }

    /// The operands of a flat run, left to right.
    fn leaves(e: &Expr, out: &mut Vec<String>) {
        match e {
            Expr::And(a, b) | Expr::Or(a, b) => {
                leaves(a, out);
                leaves(b, out);
            }
            other => out.push(show(other)),
        }
    }

    /// A flat `|` or `&` chain is no nesting: 20,000 operands parse, into a tree of
    /// logarithmic depth with the operands in the order written; mixed with `!` and
    /// parentheses the run still counts once.
    #[test]
    fn a_flat_run_of_one_operator_is_not_nesting() {
        for op in [" | ", " & "] {
            let names_list: Vec<String> = (0..20_000).map(|k| format!("i{k}")).collect();
            let chain = names_list.join(op);
            let e = parse(&chain, &origin(&chain), &names).unwrap();
            assert!(depth(&e) <= 20, "depth {}", depth(&e));
            let mut found = Vec::new();
            leaves(&e, &mut found);
            assert_eq!(found, names_list);
        }
        let mixed = format!("!({}) & i1'", vec!["i2"; 5_000].join(" | "));
        let e = parse(&mixed, &origin(&mixed), &names).unwrap();
        assert!(matches!(e, Expr::And(..)) && depth(&e) <= 20);
        let grouped = format!("({})'", vec!["i2"; 3_000].join(" & "));
        assert!(matches!(
            parse(&grouped, &origin(&grouped), &names).unwrap(),
            Expr::Next(..)
        ));
    }
}
