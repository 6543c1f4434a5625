//! The infix grammar of slugs' compiler (docs/SLUGS.md §1.6), parsed by recursive descent
//! and translated to formulas as it goes, with the compiler's precedences and its left-assoc
//! `->`.
//!
//! `X`/`next`/`()` prime their operand; integers are compiled to bit vectors ([`arith`]) with
//! each variable's minimum added back, so comparisons see real values. A `(` that may open a
//! number or a formula is tried as a comparison first, then as a bracketed formula; the error
//! that got further is reported. Bracket nesting is bounded by [`MAX_NESTING`], formula depth
//! by [`MAX_DEPTH`] and number width by [`MAX_BITS`].

use super::arith::{self, Bits, Cmp, MAX_BITS, MAX_DEPTH, Node};
use super::integers::Ints;
use super::lexer::{Keyword, Tok, Token, lex, unknown};
use super::lines::Section;
use super::report::{Fault, end_column};
use super::scope::Scope;
use crate::ir::logic::F;

/// Deepest nesting of brackets accepted, so that parsing cannot overflow the stack.
pub(super) const MAX_NESTING: usize = 100;

/// What a formula line is read against.
pub(super) struct Context<'a> {
    pub scope: &'a Scope,
    pub ints: &'a Ints,
    pub section: Section,
}

/// Parses and translates one infix formula line.
pub(super) fn parse(raw: &str, context: &Context) -> Result<F, Fault> {
    let tokens = lex(raw, context.scope, context.ints)?;
    let mut parser = Parser {
        tokens,
        pos: 0,
        depth: 0,
        end: end_column(raw),
        context,
    };
    let formula = parser.formula(false)?;
    if let Some(token) = parser.peek() {
        let hint = if token.text == "#" {
            " (`#` starts a comment only at the start of a line)"
        } else {
            ""
        };
        return Err(Fault::new(
            token.column,
            format!("unexpected `{}` after a complete formula{hint}", token.text),
        ));
    }
    Ok(formula.f)
}

fn unsupported(column: usize, what: &str) -> Fault {
    Fault::new(
        column,
        format!(
            "{what} is not supported: slugs' compiler rejects it too, since slugs takes GR(1) \
             specifications only (safety in *_TRANS, recurrence in *_LIVENESS)"
        ),
    )
}

struct Parser<'a> {
    tokens: Vec<Token>,
    pos: usize,
    depth: usize,
    end: usize,
    context: &'a Context<'a>,
}

impl Parser<'_> {
    fn peek(&self) -> Option<&Token> {
        self.tokens.get(self.pos)
    }

    fn tok(&self, ahead: usize) -> Option<&Tok> {
        self.tokens.get(self.pos + ahead).map(|t| &t.tok)
    }

    fn is(&self, ahead: usize, c: char) -> bool {
        self.tok(ahead) == Some(&Tok::Char(c))
    }

    /// The column of the current token, or of the end of the line.
    fn column(&self) -> usize {
        self.peek().map_or(self.end, |t| t.column)
    }

    /// A problem at the current token, naming it (or the end of the line).
    fn expected(&self, what: &str) -> Fault {
        match self.peek() {
            Some(t) => Fault::new(t.column, format!("expected {what}, found `{}`", t.text)),
            None => Fault::new(self.end, format!("expected {what}, but the line ends")),
        }
    }

    /// The error for the undeclared identifier at the current token.
    fn unknown_here(&self) -> Fault {
        let c = self.context;
        let token = &self.tokens[self.pos];
        unknown(&token.text, token.column, c.scope, c.ints)
    }

    fn expect(&mut self, c: char) -> Result<(), Fault> {
        if self.is(0, c) {
            self.pos += 1;
            Ok(())
        } else {
            Err(self.expected(&format!("`{c}`")))
        }
    }

    /// Runs `inner` one bracket level deeper.
    fn nested<T>(&mut self, inner: impl FnOnce(&mut Self) -> Result<T, Fault>) -> Result<T, Fault> {
        if self.depth >= MAX_NESTING {
            return Err(Fault::new(
                self.column(),
                format!("brackets are nested more than {MAX_NESTING} levels deep"),
            ));
        }
        self.depth += 1;
        let result = inner(self);
        self.depth -= 1;
        result
    }

    /// `node`, unless it is deeper than [`MAX_DEPTH`] (`column`: the operator that built it).
    fn shallow(&self, node: Node, column: usize) -> Result<Node, Fault> {
        if node.depth > MAX_DEPTH {
            return Err(Fault::new(column, arith::too_deep()));
        }
        Ok(node)
    }

    /// `bits`, unless wider than [`MAX_BITS`] or deeper than [`MAX_DEPTH`].
    fn narrow(&self, bits: Bits, column: usize) -> Result<Bits, Fault> {
        if bits.len() > MAX_BITS {
            return Err(Fault::new(
                column,
                format!("the number expression is wider than {MAX_BITS} bits"),
            ));
        }
        if bits.iter().any(|bit| bit.depth > MAX_DEPTH) {
            return Err(Fault::new(column, arith::too_deep()));
        }
        Ok(bits)
    }

    /// Length of the operator made of `seqs` (alternatives of single-character tokens) here.
    fn operator(&self, seqs: &[&str]) -> Option<usize> {
        seqs.iter()
            .find(|seq| seq.chars().enumerate().all(|(k, c)| self.is(k, c)))
            .map(|seq| seq.chars().count())
    }

    fn biimplication_op(&self) -> Option<usize> {
        self.operator(&["<-->", "<->"])
    }

    fn implication_op(&self) -> Option<usize> {
        self.operator(&["-->", "->"])
    }

    /// `Biimpl ::= Impl | Biimpl BIIMP Impl` (left-assoc).
    fn formula(&mut self, primed: bool) -> Result<Node, Fault> {
        let mut left = self.implication(primed)?;
        while let Some(len) = self.biimplication_op() {
            let column = self.column();
            self.pos += len;
            let right = self.implication(primed)?;
            left = self.shallow(Node::iff(left, right), column)?;
        }
        Ok(left)
    }

    /// `Impl ::= Xor | Impl IMP Xor` (left-assoc, as in the compiler).
    fn implication(&mut self, primed: bool) -> Result<Node, Fault> {
        let mut left = self.xor(primed)?;
        while let Some(len) = self.implication_op() {
            let column = self.column();
            self.pos += len;
            let right = self.xor(primed)?;
            left = self.shallow(Node::implies(left, right), column)?;
        }
        Ok(left)
    }

    /// `Xor ::= Disj | Xor '^' Disj`: parses in the compiler, but its translation fails.
    fn xor(&mut self, primed: bool) -> Result<Node, Fault> {
        let left = self.disjunction(primed)?;
        if self.is(0, '^') {
            return Err(Fault::new(
                self.column(),
                "`^` (xor) is not supported in infix formulas: slugs' compiler fails on it too; \
                 write `!(a <-> b)`, or the whole line in prefix notation",
            ));
        }
        Ok(left)
    }

    /// `Disj ::= Conj | Disj OR Conj` with `|`, `||`, `\/`.
    fn disjunction(&mut self, primed: bool) -> Result<Node, Fault> {
        let mut left = self.conjunction(primed)?;
        while let Some(len) = self.operator(&["||", "|", "\\/"]) {
            let column = self.column();
            self.pos += len;
            let right = self.conjunction(primed)?;
            left = self.shallow(Node::or(left, right), column)?;
        }
        Ok(left)
    }

    /// `Conj ::= BinT | Conj AND BinT` with `&`, `&&`, `/\`.
    fn conjunction(&mut self, primed: bool) -> Result<Node, Fault> {
        let mut left = self.binary_temporal(primed)?;
        while let Some(len) = self.operator(&["&&", "&", "/\\"]) {
            let column = self.column();
            self.pos += len;
            let right = self.binary_temporal(primed)?;
            left = self.shallow(Node::and(left, right), column)?;
        }
        Ok(left)
    }

    /// `BinT ::= Unary | BinT ('U'|'W') Unary`: the temporal operators are rejected.
    fn binary_temporal(&mut self, primed: bool) -> Result<Node, Fault> {
        let left = self.unary(primed)?;
        match self.tok(0) {
            Some(Tok::Keyword(Keyword::Until)) => Err(unsupported(self.column(), "`U` (until)")),
            Some(Tok::Keyword(Keyword::WeakUntil)) => {
                Err(unsupported(self.column(), "`W` (weak until)"))
            }
            _ => Ok(left),
        }
    }

    /// `Unary ::= Atomic | UOP Unary`; negations and one next, read in a loop.
    fn unary(&mut self, primed: bool) -> Result<Node, Fault> {
        let mut negations = 0usize;
        let mut next = primed;
        loop {
            let column = self.column();
            let next_len = match self.tok(0) {
                Some(Tok::Char('!' | '~')) => {
                    negations += 1;
                    self.pos += 1;
                    continue;
                }
                Some(Tok::Keyword(Keyword::X | Keyword::Next)) => 1,
                Some(Tok::Char('(')) if self.is(1, ')') => 2,
                Some(Tok::Keyword(Keyword::Globally)) => {
                    return Err(unsupported(column, "`G` (always)"));
                }
                Some(Tok::Keyword(Keyword::Finally)) => {
                    return Err(unsupported(column, "`F` (eventually)"));
                }
                Some(Tok::Char('[')) if self.is(1, ']') => {
                    return Err(unsupported(column, "`[]` (always)"));
                }
                Some(Tok::Char('<')) if self.is(1, '>') => {
                    return Err(unsupported(column, "`<>` (eventually)"));
                }
                _ => break,
            };
            if next {
                return Err(Fault::new(
                    column,
                    "next cannot be nested: this is already inside `X`/`next` (or primed)",
                ));
            }
            next = true;
            self.pos += next_len;
        }
        let column = self.column();
        let mut f = self.atomic(next)?;
        for _ in 0..negations {
            f = self.shallow(Node::not(f), column)?;
        }
        Ok(f)
    }

    /// `Atomic ::= TRUE | FALSE | ( Biimpl ) | [ Biimpl ] | boolID | Compare`.
    fn atomic(&mut self, primed: bool) -> Result<Node, Fault> {
        let column = self.column();
        match self.tok(0).cloned() {
            Some(Tok::Keyword(Keyword::True)) => {
                self.pos += 1;
                Ok(Node::constant(true))
            }
            Some(Tok::Keyword(Keyword::False)) => {
                self.pos += 1;
                Ok(Node::constant(false))
            }
            Some(Tok::Char('(')) => {
                let start = self.pos;
                let as_number = self.compare(primed);
                let Err(number_fault) = as_number else {
                    return as_number;
                };
                self.pos = start;
                let as_formula = self.bracketed(primed, ')');
                match as_formula {
                    Err(formula_fault) if number_fault.column > formula_fault.column => {
                        Err(number_fault)
                    }
                    other => other,
                }
            }
            Some(Tok::Char('[')) => self.bracketed(primed, ']'),
            Some(Tok::Bool {
                var,
                primed: ticked,
            }) => {
                if ticked && primed {
                    return Err(Fault::new(column, nested_next(&self.tokens[self.pos].text)));
                }
                self.pos += 1;
                let c = self.context;
                let leaf = c.scope.leaf(var, primed || ticked, c.section);
                leaf.map(Node::leaf).map_err(|m| Fault::new(column, m))
            }
            Some(Tok::Int { .. } | Tok::Numeral(_)) => self.compare(primed),
            Some(Tok::Unknown) => Err(self.unknown_here()),
            _ => Err(self.expected("a formula")),
        }
    }

    /// `( Biimpl )` or `[ Biimpl ]`, from the opening bracket.
    fn bracketed(&mut self, primed: bool, close: char) -> Result<Node, Fault> {
        self.nested(|p| {
            p.pos += 1;
            let f = p.formula(primed)?;
            p.expect(close)?;
            Ok(f)
        })
    }

    /// `Compare ::= NumExpr CMP NumExpr` (non-associative).
    fn compare(&mut self, primed: bool) -> Result<Node, Fault> {
        let column = self.column();
        let left = self.number(primed)?;
        let (op, len) = if self.is(0, '=') {
            (Cmp::Eq, 1)
        } else if self.is(0, '!') && self.is(1, '=') {
            (Cmp::Ne, 2)
        } else if self.is(0, '<') && self.is(1, '=') {
            (Cmp::Le, 2)
        } else if self.is(0, '<') {
            (Cmp::Lt, 1)
        } else if self.is(0, '>') && self.is(1, '=') {
            (Cmp::Ge, 2)
        } else if self.is(0, '>') {
            (Cmp::Gt, 1)
        } else {
            return Err(self.expected(
                "a comparison (`=`, `!=`, `<`, `<=`, `>`, `>=`) after a number expression; \
                 integer variables may only appear in comparisons",
            ));
        };
        self.pos += len;
        let right = self.number(primed)?;
        self.shallow(arith::compare(op, &left, &right), column)
    }

    /// `NumExpr ::= Mult | Mult '+' NumExpr` (right-assoc, as in the compiler).
    fn number(&mut self, primed: bool) -> Result<Bits, Fault> {
        let column = self.column();
        let mut terms = vec![self.multiplicative(primed)?];
        loop {
            if self.is(0, '+') {
                self.pos += 1;
                terms.push(self.multiplicative(primed)?);
            } else if self.is(0, '-') && self.implication_op().is_none() {
                return Err(Fault::new(
                    self.column(),
                    "subtraction `-` is not supported: slugs' compiler has only `+` (move the \
                     term to the other side of the comparison)",
                ));
            } else {
                break;
            }
        }
        let mut sum = terms.pop().unwrap_or_default();
        while let Some(term) = terms.pop() {
            sum = self.narrow(arith::add(term, sum), column)?;
        }
        Ok(sum)
    }

    /// `Mult ::= Lsbo | Lsbo '*' Lsbo`: the product parses in the compiler but fails there.
    fn multiplicative(&mut self, primed: bool) -> Result<Bits, Fault> {
        let value = self.overwrite(primed)?;
        if self.is(0, '*') {
            return Err(Fault::new(
                self.column(),
                "multiplication `*` is not supported: slugs' compiler fails on it too",
            ));
        }
        Ok(value)
    }

    /// `Lsbo ::= NumAtom | NumAtom LEASTSIGNIFICANTBITOVERWRITES NumAtom`: the left bits
    /// replace the low bits of the right, which must have more bits.
    fn overwrite(&mut self, primed: bool) -> Result<Bits, Fault> {
        let low = self.number_atom(primed)?;
        if self.tok(0) != Some(&Tok::Keyword(Keyword::Lsbo)) {
            return Ok(low);
        }
        let column = self.column();
        self.pos += 1;
        let mut high = self.number_atom(primed)?;
        if low.len() >= high.len() {
            return Err(Fault::new(
                column,
                format!(
                    "LEASTSIGNIFICANTBITOVERWRITES needs fewer bits on its left ({}) than on its \
                     right ({})",
                    low.len(),
                    high.len()
                ),
            ));
        }
        high.splice(..low.len(), low);
        Ok(high)
    }

    /// `NumAtom ::= numID | numeral | '(' NumExpr ')'`.
    fn number_atom(&mut self, primed: bool) -> Result<Bits, Fault> {
        let column = self.column();
        match self.tok(0).cloned() {
            Some(Tok::Numeral(value)) => {
                self.pos += 1;
                Ok(arith::numeral(value))
            }
            Some(Tok::Int {
                index,
                primed: ticked,
            }) => {
                let text = self.tokens[self.pos].text.clone();
                self.pos += 1;
                if ticked && primed {
                    return Err(Fault::new(column, nested_next(&text)));
                }
                let c = self.context;
                let var = &c.ints.vars[index];
                let bits = var
                    .bits
                    .iter()
                    .map(|&bit| {
                        c.scope
                            .leaf(bit, primed || ticked, c.section)
                            .map(Node::leaf)
                    })
                    .collect::<Result<Bits, String>>()
                    .map_err(|m| {
                        Fault::new(column, format!("{m} (it is a bit of the integer `{text}`)"))
                    })?;
                match u128::try_from(var.min) {
                    Ok(0) => Ok(bits),
                    Ok(min) => self.narrow(arith::add(bits, arith::numeral(min)), column),
                    Err(_) => Err(Fault::new(
                        column,
                        format!(
                            "`{}` has a negative minimum {}: slugs' compiler loops forever on \
                             such variables in expressions, so they are not supported",
                            var.name, var.min
                        ),
                    )),
                }
            }
            Some(Tok::Char('(')) => self.nested(|p| {
                p.pos += 1;
                let value = p.number(primed)?;
                p.expect(')')?;
                Ok(value)
            }),
            Some(Tok::Bool { .. }) => Err(Fault::new(
                column,
                format!(
                    "`{}` is a Boolean, but comparisons and `+` take integer variables and \
                     numbers (compare Booleans with `<->`)",
                    self.tokens[self.pos].text
                ),
            )),
            Some(Tok::Unknown) => Err(self.unknown_here()),
            _ => Err(self.expected("a number or an integer variable")),
        }
    }
}

/// What the reader says of a primed name inside `X`/`next`.
fn nested_next(name: &str) -> String {
    format!("`{name}` is primed inside `X`/`next`: next cannot be nested")
}
