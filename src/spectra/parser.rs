//! Spectra's grammar, by recursive descent over the tokens of [`super::lexer`]: a module's
//! imports and declarations, and expressions with Spectra's precedence (loosest first):
//! `->`/`implies` (right-associative), `<->`/`iff`, `|`/`or`/`xor`, `&`/`and`, comparisons,
//! `+ -`, `* / mod`, `SINCE`/`TRIGGERED`, then the unary `! - next PREV Y H O`.
//! Constructs beyond GR(1) (`weight`, regular expressions) are refused at their keyword, never
//! skipped; a `counter` is read as the monitor Spectra translates it to ([`counter`]).

use super::Fault;
use super::ast::{At, Constraint, Decl, Expr, Kind, Module, Op, Side, Temporal, Type};
use super::lexer::{Tok, Token};

mod counter;

/// Declarations that are beyond what specmend reads, and why.
const REFUSED: [(&str, &str); 2] = [
    (
        "weight",
        "`weight` declarations are Spectra's quantitative extension (energy games), beyond GR(1)",
    ),
    (
        "regexp",
        "regular-expression triggers are beyond GR(1) as specmend solves it",
    ),
];

/// The parser's cursor over one file's tokens.
pub struct Parser<'t> {
    tokens: &'t [Token],
    next: usize,
    source: &'t str,
}

/// Parses one file.
///
/// # Errors
/// The first token that does not fit, located, saying what was expected.
pub fn parse(tokens: &[Token], source: &str) -> Result<Module, Fault> {
    Parser {
        tokens,
        next: 0,
        source,
    }
    .module()
}

impl<'t> Parser<'t> {
    fn peek(&self) -> &Tok {
        &self.tokens[self.next.min(self.tokens.len() - 1)].tok
    }

    fn peek_at(&self, ahead: usize) -> &Tok {
        &self.tokens[(self.next + ahead).min(self.tokens.len() - 1)].tok
    }

    fn here(&self) -> At {
        let t = &self.tokens[self.next.min(self.tokens.len() - 1)];
        At {
            line: t.line,
            column: t.column,
        }
    }

    fn bump(&mut self) -> Tok {
        let t = self.peek().clone();
        if self.next < self.tokens.len() - 1 {
            self.next += 1;
        }
        t
    }

    fn fault(&self, message: impl Into<String>) -> Fault {
        let at = self.here();
        Fault::at(at.line, at.column, message)
    }

    /// What the next token is, for "expected X, found Y".
    fn found(&self) -> String {
        match self.peek() {
            Tok::Name(n) => format!("`{n}`"),
            Tok::Number(n) => format!("`{n}`"),
            Tok::Str(s) => format!("\"{s}\""),
            Tok::Sym(s) => format!("`{s}`"),
            Tok::End => "the end of the file".into(),
        }
    }

    fn expected(&self, what: &str) -> Fault {
        self.fault(format!("expected {what}, found {}", self.found()))
    }

    fn is_sym(&self, s: &str) -> bool {
        matches!(self.peek(), Tok::Sym(t) if *t == s)
    }

    fn is_word(&self, w: &str) -> bool {
        matches!(self.peek(), Tok::Name(n) if n == w)
    }

    fn eat_sym(&mut self, s: &str) -> bool {
        let yes = self.is_sym(s);
        if yes {
            self.bump();
        }
        yes
    }

    fn eat_word(&mut self, w: &str) -> bool {
        let yes = self.is_word(w);
        if yes {
            self.bump();
        }
        yes
    }

    fn sym(&mut self, s: &str) -> Result<(), Fault> {
        if self.eat_sym(s) {
            Ok(())
        } else {
            Err(self.expected(&format!("`{s}`")))
        }
    }

    fn name(&mut self, what: &str) -> Result<String, Fault> {
        match self.peek() {
            Tok::Name(n) => {
                let n = n.clone();
                self.bump();
                Ok(n)
            }
            _ => Err(self.expected(what)),
        }
    }

    fn module(&mut self) -> Result<Module, Fault> {
        let mut imports = Vec::new();
        while self.is_word("import") {
            imports.push(self.import()?);
        }
        if !(self.eat_word("module") || self.eat_word("spec")) {
            return Err(self.expected("`module NAME` (or `spec NAME`)"));
        }
        let name = self.name("the module's name")?;
        let mut decls = Vec::new();
        while *self.peek() != Tok::End {
            if self.is_word("import") {
                imports.push(self.import()?);
                continue;
            }
            self.decl(&mut decls)?;
        }
        Ok(Module {
            name,
            imports,
            decls,
        })
    }

    fn import(&mut self) -> Result<(String, At), Fault> {
        self.bump();
        let at = self.here();
        match self.bump() {
            Tok::Str(path) => {
                self.eat_sym(";");
                Ok((path, at))
            }
            _ => Err(Fault::at(
                at.line,
                at.column,
                "expected the imported file's path in double quotes",
            )),
        }
    }

    fn decl(&mut self, out: &mut Vec<Decl>) -> Result<(), Fault> {
        let at = self.here();
        let word = match self.peek() {
            Tok::Name(w) => w.clone(),
            _ => return Err(self.expected("a declaration (`env`, `sys`, `asm`, `gar`, …)")),
        };
        if let Some((_, why)) = REFUSED.iter().find(|(k, _)| *k == word) {
            return Err(self.fault(*why));
        }
        match word.as_str() {
            "env" | "sys" | "aux" => {
                self.bump();
                let side = match word.as_str() {
                    "env" => Side::Env,
                    "sys" => Side::Sys,
                    _ => Side::Aux,
                };
                let ty = self.ty()?;
                let at = self.here();
                let name = self.name("the variable's name")?;
                self.sym(";")?;
                out.push(Decl::Var { side, ty, name, at });
            }
            "type" => {
                self.bump();
                let name = self.name("the type's name")?;
                self.sym("=")?;
                let ty = self.ty()?;
                self.eat_sym(";");
                out.push(Decl::TypeDef { name, ty, at });
            }
            "define" => {
                self.bump();
                // One or more `name[dims] := expr;` entries.
                loop {
                    let at = self.here();
                    let name = self.name("the define's name")?;
                    let mut dims = Vec::new();
                    while self.eat_sym("[") {
                        dims.push(self.expr()?);
                        self.sym("]")?;
                    }
                    self.sym(":=")?;
                    let expr = self.expr()?;
                    self.sym(";")?;
                    out.push(Decl::Define {
                        name,
                        dims,
                        expr,
                        at,
                    });
                    let more = matches!(self.peek(), Tok::Name(_))
                        && matches!(self.peek_at(1), Tok::Sym(":=") | Tok::Sym("["))
                        && !self.starts_decl();
                    if !more {
                        break;
                    }
                }
            }
            "predicate" => {
                self.bump();
                let name = self.name("the predicate's name")?;
                let mut params = Vec::new();
                self.sym("(")?;
                while !self.is_sym(")") {
                    let ty = self.ty()?;
                    params.push((ty, self.name("the parameter's name")?));
                    if !self.eat_sym(",") {
                        break;
                    }
                }
                self.sym(")")?;
                let body = if self.eat_sym("{") {
                    let body = self.expr()?;
                    self.eat_sym(";");
                    self.sym("}")?;
                    body
                } else {
                    self.sym(":")?;
                    let body = self.expr()?;
                    self.sym(";")?;
                    body
                };
                out.push(Decl::Predicate {
                    name,
                    params,
                    body,
                    at,
                });
            }
            "pattern" => {
                self.bump();
                let name = self.name("the pattern's name")?;
                let mut params = Vec::new();
                self.sym("(")?;
                while !self.is_sym(")") {
                    params.push(self.name("a parameter's name")?);
                    if !self.eat_sym(",") {
                        break;
                    }
                }
                self.sym(")")?;
                self.sym("{")?;
                let mut vars = Vec::new();
                while self.eat_word("var") {
                    let ty = self.ty()?;
                    let at = self.here();
                    let var = self.name("the variable's name")?;
                    self.sym(";")?;
                    vars.push((ty, var, at));
                }
                let body = self.block()?;
                out.push(Decl::Pattern {
                    name,
                    params,
                    vars,
                    body,
                    at,
                });
            }
            "monitor" => {
                self.bump();
                let ty = self.ty()?;
                let name = self.name("the monitor's name")?;
                self.sym("{")?;
                let body = self.block()?;
                out.push(Decl::Monitor {
                    ty,
                    name,
                    body,
                    at,
                    keyword: "monitor",
                });
            }
            "counter" => {
                self.bump();
                out.push(self.counter(at)?);
            }
            "asm" | "assumption" | "gar" | "guarantee" => {
                self.bump();
                let kind = if word.starts_with('a') {
                    Kind::Assumption
                } else {
                    Kind::Guarantee
                };
                let mut params = Vec::new();
                let label = match (self.peek(), self.peek_at(1)) {
                    (Tok::Name(n), Tok::Sym(":")) if !is_keyword(n) => {
                        let n = n.clone();
                        self.bump();
                        self.bump();
                        Some(n)
                    }
                    (Tok::Name(n), Tok::Sym("{")) if !is_keyword(n) => {
                        // `asm A10{Int(0..N) i, …}: …`, a parametric constraint.
                        let n = n.clone();
                        self.bump();
                        self.bump();
                        loop {
                            let at = self.here();
                            let ty = self.ty()?;
                            let name = self.name("the parameter's name")?;
                            params.push((ty, name, at));
                            if !self.eat_sym(",") {
                                break;
                            }
                        }
                        self.sym("}")?;
                        self.sym(":")?;
                        Some(n)
                    }
                    _ => None,
                };
                let constraint = self.constraint()?;
                self.sym(";")?;
                out.push(Decl::Rule {
                    kind,
                    label,
                    params,
                    constraint,
                });
            }
            _ => {
                return Err(self.expected(
                    "a declaration (`env`, `sys`, `aux`, `type`, `define`, `predicate`, \
                     `pattern`, `monitor`, `asm`, `gar`)",
                ));
            }
        }
        Ok(())
    }

    /// Whether the next token begins a new declaration (ends a `define` block).
    fn starts_decl(&self) -> bool {
        matches!(self.peek(), Tok::Name(n) if DECL_WORDS.contains(&n.as_str()))
    }

    /// Constraints up to the closing `}` of a pattern or monitor.
    fn block(&mut self) -> Result<Vec<Constraint>, Fault> {
        let mut body = Vec::new();
        while !self.eat_sym("}") {
            if *self.peek() == Tok::End {
                return Err(self.expected("`}`"));
            }
            body.push(self.constraint()?);
            self.sym(";")?;
        }
        Ok(body)
    }

    fn constraint(&mut self) -> Result<Constraint, Fault> {
        let at = self.here();
        let start = self.tokens[self.next].offset;
        let temporal = if self.eat_word("GF") || self.eat_word("alwEv") {
            Temporal::AlwaysEventually
        } else if self.eat_word("G") || self.eat_word("alw") || self.eat_word("trans") {
            Temporal::Always
        } else {
            self.eat_word("ini");
            Temporal::Initial
        };
        let expr = self.expr()?;
        Ok(Constraint {
            temporal,
            expr,
            at,
            text: self.text_from(start),
        })
    }

    /// The source from byte `start` to the next token, whitespace collapsed: a constraint's
    /// text as reported.
    fn text_from(&self, start: usize) -> String {
        let end = self.tokens[self.next].offset;
        self.source[start..end]
            .split_whitespace()
            .collect::<Vec<_>>()
            .join(" ")
    }

    fn ty(&mut self) -> Result<Type, Fault> {
        let at = self.here();
        let base = if self.eat_word("boolean") {
            Type::Boolean
        } else if self.eat_word("Int") {
            self.sym("(")?;
            let lo = self.additive()?;
            self.sym("..")?;
            let hi = self.additive()?;
            self.sym(")")?;
            Type::Int(Box::new(lo), Box::new(hi))
        } else if self.eat_sym("{") {
            let mut values = Vec::new();
            loop {
                values.push(self.name("an enumeration value")?);
                if !self.eat_sym(",") {
                    break;
                }
            }
            self.sym("}")?;
            Type::Enum(values)
        } else {
            match self.peek() {
                Tok::Name(n) if !is_keyword(n) => {
                    let n = n.clone();
                    self.bump();
                    Type::Named(n, at)
                }
                _ => return Err(self.expected("a type (`boolean`, `Int(a..b)`, `{A, B}`)")),
            }
        };
        let mut dims = Vec::new();
        while self.eat_sym("[") {
            dims.push(self.expr()?);
            self.sym("]")?;
        }
        Ok(if dims.is_empty() {
            base
        } else {
            Type::Array(Box::new(base), dims)
        })
    }

    /// An expression (the loosest level: `->`).
    pub fn expr(&mut self) -> Result<Expr, Fault> {
        let at = self.here();
        let left = self.iff()?;
        if self.eat_sym("->") || self.eat_word("implies") {
            let right = self.expr()?;
            return Ok(Expr::Binary(
                Op::Implies,
                Box::new(left),
                Box::new(right),
                at,
            ));
        }
        Ok(left)
    }

    fn iff(&mut self) -> Result<Expr, Fault> {
        let at = self.here();
        let mut left = self.or()?;
        while self.eat_sym("<->") || self.eat_word("iff") {
            let right = self.or()?;
            left = Expr::Binary(Op::Iff, Box::new(left), Box::new(right), at);
        }
        Ok(left)
    }

    fn or(&mut self) -> Result<Expr, Fault> {
        let at = self.here();
        let mut left = self.and()?;
        loop {
            let op = if self.eat_sym("|") || self.eat_word("or") {
                Op::Or
            } else if self.eat_word("xor") {
                Op::Xor
            } else {
                return Ok(left);
            };
            let right = self.and()?;
            left = Expr::Binary(op, Box::new(left), Box::new(right), at);
        }
    }

    fn and(&mut self) -> Result<Expr, Fault> {
        let at = self.here();
        let mut left = self.relation()?;
        while self.eat_sym("&") || self.eat_word("and") {
            let right = self.relation()?;
            left = Expr::Binary(Op::And, Box::new(left), Box::new(right), at);
        }
        Ok(left)
    }

    fn relation(&mut self) -> Result<Expr, Fault> {
        let at = self.here();
        let left = self.remainder()?;
        let op = match self.peek() {
            Tok::Sym("=") => Op::Eq,
            Tok::Sym("!=") => Op::Ne,
            Tok::Sym("<") => Op::Lt,
            Tok::Sym("<=") => Op::Le,
            Tok::Sym(">") => Op::Gt,
            Tok::Sym(">=") => Op::Ge,
            _ => return Ok(left),
        };
        self.bump();
        let right = self.remainder()?;
        Ok(Expr::Binary(op, Box::new(left), Box::new(right), at))
    }

    /// `mod` binds looser than `+` in Spectra: `x + 1 mod 3` is `(x + 1) mod 3`.
    fn remainder(&mut self) -> Result<Expr, Fault> {
        let at = self.here();
        let mut left = self.additive()?;
        while self.eat_word("mod") || self.eat_sym("%") {
            let right = self.additive()?;
            left = Expr::Binary(Op::Mod, Box::new(left), Box::new(right), at);
        }
        Ok(left)
    }

    fn additive(&mut self) -> Result<Expr, Fault> {
        let at = self.here();
        let mut left = self.multiplicative()?;
        loop {
            let op = if self.eat_sym("+") {
                Op::Add
            } else if self.eat_sym("-") {
                Op::Sub
            } else {
                return Ok(left);
            };
            let right = self.multiplicative()?;
            left = Expr::Binary(op, Box::new(left), Box::new(right), at);
        }
    }

    fn multiplicative(&mut self) -> Result<Expr, Fault> {
        let at = self.here();
        let mut left = self.past()?;
        loop {
            let op = if self.eat_sym("*") {
                Op::Mul
            } else if self.eat_sym("/") {
                Op::Div
            } else {
                return Ok(left);
            };
            let right = self.past()?;
            left = Expr::Binary(op, Box::new(left), Box::new(right), at);
        }
    }

    fn past(&mut self) -> Result<Expr, Fault> {
        let at = self.here();
        let mut left = self.unary()?;
        loop {
            let op = if self.eat_word("SINCE") {
                Op::Since
            } else if self.eat_word("TRIGGERED") {
                Op::Triggered
            } else {
                return Ok(left);
            };
            let right = self.unary()?;
            left = Expr::Binary(op, Box::new(left), Box::new(right), at);
        }
    }

    fn unary(&mut self) -> Result<Expr, Fault> {
        let at = self.here();
        if self.eat_sym("!") || self.eat_word("not") {
            return Ok(Expr::Not(Box::new(self.unary()?), at));
        }
        if self.eat_sym("-") {
            return Ok(Expr::Neg(Box::new(self.unary()?), at));
        }
        let call_like = matches!(self.peek_at(1), Tok::Sym("("));
        if call_like {
            let wrap: Option<fn(Box<Expr>, At) -> Expr> = match self.peek() {
                Tok::Name(n) if n == "next" || n == "X" => Some(Expr::Next),
                Tok::Name(n) if n == "PREV" || n == "Y" => Some(Expr::Prev),
                Tok::Name(n) if n == "H" || n == "HISTORICALLY" => Some(Expr::Historically),
                Tok::Name(n) if n == "O" || n == "ONCE" => Some(Expr::Once),
                _ => None,
            };
            if let Some(wrap) = wrap {
                self.bump();
                self.sym("(")?;
                let inner = self.expr()?;
                self.sym(")")?;
                return Ok(wrap(Box::new(inner), at));
            }
        }
        // Past operators are prefix operators too: `Y a & b` is `(Y a) & b`.
        let prefix: Option<fn(Box<Expr>, At) -> Expr> = match self.peek() {
            Tok::Name(n) if n == "PREV" || n == "Y" => Some(Expr::Prev),
            Tok::Name(n) if n == "H" || n == "HISTORICALLY" => Some(Expr::Historically),
            Tok::Name(n) if n == "O" || n == "ONCE" => Some(Expr::Once),
            _ => None,
        };
        if let Some(wrap) = prefix {
            self.bump();
            return Ok(wrap(Box::new(self.unary()?), at));
        }
        self.primary()
    }

    fn primary(&mut self) -> Result<Expr, Fault> {
        let at = self.here();
        match self.peek().clone() {
            Tok::Number(n) => {
                self.bump();
                Ok(Expr::Number(n, at))
            }
            Tok::Sym("(") => {
                self.bump();
                let e = self.expr()?;
                self.sym(")")?;
                Ok(e)
            }
            Tok::Sym("{") => {
                self.bump();
                let mut items = Vec::new();
                loop {
                    items.push(self.expr()?);
                    if !self.eat_sym(",") {
                        break;
                    }
                }
                self.sym("}")?;
                Ok(Expr::List(items, at))
            }
            Tok::Name(n) => {
                self.bump();
                match n.as_str() {
                    "TRUE" | "true" => return Ok(Expr::Bool(true, at)),
                    "FALSE" | "false" => return Ok(Expr::Bool(false, at)),
                    "ite" if self.is_sym("(") => {
                        self.bump();
                        let c = self.expr()?;
                        self.sym(",")?;
                        let a = self.expr()?;
                        self.sym(",")?;
                        let b = self.expr()?;
                        self.sym(")")?;
                        return Ok(Expr::Ite(Box::new(c), Box::new(a), Box::new(b), at));
                    }
                    "if" => {
                        let c = self.expr()?;
                        if !self.eat_word("then") {
                            return Err(self.expected("`then`"));
                        }
                        let a = self.expr()?;
                        if !self.eat_word("else") {
                            return Err(self.expected("`else`"));
                        }
                        let b = self.expr()?;
                        return Ok(Expr::Ite(Box::new(c), Box::new(a), Box::new(b), at));
                    }
                    "forall" | "exists"
                        if matches!(self.peek(), Tok::Name(_))
                            && matches!(self.peek_at(1), Tok::Name(w) if w == "in") =>
                    {
                        let var = self.name("the quantified variable")?;
                        self.bump();
                        // `in {a..b}` or, as `amba_parametric` writes it, `in Int(a..b)`.
                        let close = if self.eat_word("Int") {
                            self.sym("(")?;
                            ")"
                        } else {
                            self.sym("{")?;
                            "}"
                        };
                        let from = self.additive()?;
                        self.sym("..")?;
                        let to = self.additive()?;
                        self.sym(close)?;
                        self.sym(".")?;
                        let body = self.expr()?;
                        return Ok(Expr::Quantified {
                            all: n == "forall",
                            var,
                            from: Box::new(from),
                            to: Box::new(to),
                            body: Box::new(body),
                            at,
                        });
                    }
                    _ => {}
                }
                if is_keyword(&n) {
                    return Err(Fault::at(
                        at.line,
                        at.column,
                        format!("expected an expression, found the keyword `{n}`"),
                    ));
                }
                if self.eat_sym("(") {
                    let mut args = Vec::new();
                    while !self.is_sym(")") {
                        args.push(self.expr()?);
                        if !self.eat_sym(",") {
                            break;
                        }
                    }
                    self.sym(")")?;
                    return Ok(Expr::Call(n, args, at));
                }
                let mut index = Vec::new();
                while self.eat_sym("[") {
                    index.push(self.expr()?);
                    self.sym("]")?;
                }
                Ok(if index.is_empty() {
                    Expr::Name(n, at)
                } else {
                    Expr::Index(n, index, at)
                })
            }
            _ => Err(self.expected("an expression")),
        }
    }
}

/// Words that begin a declaration.
const DECL_WORDS: [&str; 16] = [
    "env",
    "sys",
    "aux",
    "type",
    "define",
    "predicate",
    "pattern",
    "monitor",
    "asm",
    "assumption",
    "gar",
    "guarantee",
    "import",
    "weight",
    "counter",
    "regexp",
];

/// Words that cannot name a variable, define or label.
fn is_keyword(word: &str) -> bool {
    DECL_WORDS.contains(&word)
        || matches!(
            word,
            "G" | "GF"
                | "alw"
                | "alwEv"
                | "ini"
                | "trans"
                | "next"
                | "PREV"
                | "and"
                | "or"
                | "not"
                | "xor"
                | "implies"
                | "iff"
                | "mod"
                | "SINCE"
                | "TRIGGERED"
                | "module"
                | "var"
        )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn module(source: &str) -> Result<Module, Fault> {
        parse(&super::super::lexer::lex(source)?, source)
    }

    #[test]
    fn precedence_is_spectras() {
        let m = module("module M sys boolean a; gar G a & b | c -> d <-> e;").unwrap();
        let Decl::Rule { constraint, .. } = &m.decls[1] else {
            panic!("{:?}", m.decls)
        };
        assert_eq!(constraint.temporal, Temporal::Always);
        let Expr::Binary(Op::Implies, left, right, _) = &constraint.expr else {
            panic!("{:?}", constraint.expr)
        };
        assert!(matches!(**left, Expr::Binary(Op::Or, ..)));
        assert!(matches!(**right, Expr::Binary(Op::Iff, ..)));
    }

    #[test]
    fn declarations_of_every_kind() {
        let m = module(
            "import \"p.spectra\"\nmodule M\ntype T = {A, B};\nenv T t;\nsys Int(0..3)[2] n;\n\
             define d := t = A; e := n[0] > 1;\npredicate p(Int(0..3) i): n[1] = i;\n\
             pattern q(x) { var boolean s; s; G next(s) iff x; GF s; }\n\
             monitor boolean m { m; G next(m) = PREV(d); }\nasm l: GF t = B;\n",
        )
        .unwrap();
        assert_eq!(m.imports.len(), 1);
        assert_eq!(m.decls.len(), 9);
        assert!(matches!(&m.decls[8], Decl::Rule { label: Some(l), .. } if l == "l"));
    }

    #[test]
    fn a_counter_is_a_monitor_with_its_translation() {
        let m = module(
            "module M\nenv boolean p;\ncounter c(0..3) { c = 0; inc: p; reset: !p; overflow: keep; }",
        )
        .unwrap();
        let Decl::Monitor {
            ty, body, keyword, ..
        } = &m.decls[1]
        else {
            panic!("{:?}", m.decls[1]);
        };
        assert_eq!(*keyword, "counter");
        assert!(matches!(ty, Type::Int(..)));
        // The initial clause, `inc`, `reset`, and the step that keeps the value.
        let kinds: Vec<_> = body.iter().map(|c| (c.temporal, c.text.as_str())).collect();
        assert_eq!(
            kinds,
            [
                (Temporal::Initial, "c = 0"),
                (Temporal::Always, "inc: p"),
                (Temporal::Always, "reset: !p"),
                (Temporal::Always, "keeps its value unless inc, dec or reset"),
            ]
        );
    }

    #[test]
    fn refusals_and_errors_are_located() {
        let e = module("module M\nweight w: 1 x;").unwrap_err();
        assert_eq!((e.line, e.column), (2, 1));
        assert!(e.message.contains("beyond GR(1)"), "{}", e.message);
        let e = module("module M\ncounter c(0..3) {\n  overflow: keep;\n  overflow: wrap;\n}")
            .unwrap_err();
        assert_eq!(e.line, 4);
        assert!(
            e.message.contains("expected `keep`, `modulo` or `false`"),
            "{}",
            e.message
        );
        let e =
            module("module M\ncounter c(0..3) {\n  reset: TRUE;\n  reset: FALSE;\n}").unwrap_err();
        assert_eq!((e.line, e.column), (4, 3));
        assert!(e.message.contains("one `reset:` clause"), "{}", e.message);
        let e = module("module M\nsys boolean a\ngar a;").unwrap_err();
        assert_eq!(e.line, 3);
        assert!(e.message.contains("expected `;`"), "{}", e.message);
    }
}
