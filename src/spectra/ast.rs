//! A Spectra module as written: declarations and the expressions of its constraints, each
//! with the place it starts, before any name is resolved.

/// Where something starts in its file (1-based line and character column).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub struct At {
    pub line: usize,
    pub column: usize,
}

/// A type as written.
#[derive(Clone, Debug, PartialEq)]
pub enum Type {
    Boolean,
    /// `{A, B, C}`.
    Enum(Vec<String>),
    /// `Int(lo..hi)`, bounds as expressions (defines may name them).
    Int(Box<Expr>, Box<Expr>),
    /// A `type` defined in the module.
    Named(String, At),
    /// `T[n][m]…`.
    Array(Box<Type>, Vec<Expr>),
}

/// Who declares a variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Side {
    Env,
    Sys,
    /// `aux`: the system's, as Spectra's auxiliary variables are.
    Aux,
}

/// Whether a constraint is an assumption or a guarantee.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    Assumption,
    Guarantee,
}

/// The temporal form of a constraint.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Temporal {
    /// No operator (or `ini`): the initial state.
    Initial,
    /// `G` / `alw` / `trans`: every step.
    Always,
    /// `GF` / `alwEv`: infinitely often.
    AlwaysEventually,
}

/// One constraint: `Temporal expr` (inside a pattern or monitor, or at top level).
#[derive(Clone, Debug, PartialEq)]
pub struct Constraint {
    pub temporal: Temporal,
    pub expr: Expr,
    pub at: At,
    /// The constraint as written, whitespace collapsed (what a core quotes).
    pub text: String,
}

/// A top-level declaration.
#[derive(Clone, Debug, PartialEq)]
pub enum Decl {
    Var {
        side: Side,
        ty: Type,
        name: String,
        at: At,
    },
    TypeDef {
        name: String,
        ty: Type,
        at: At,
    },
    /// `name[i][j] := expr` (an indexed define has `dims`, and its expression is a list of
    /// entries when written `{…, …}`).
    Define {
        name: String,
        dims: Vec<Expr>,
        expr: Expr,
        at: At,
    },
    Predicate {
        name: String,
        params: Vec<(Type, String)>,
        body: Expr,
        at: At,
    },
    Pattern {
        name: String,
        params: Vec<String>,
        vars: Vec<(Type, String, At)>,
        body: Vec<Constraint>,
        at: At,
    },
    Monitor {
        ty: Type,
        name: String,
        body: Vec<Constraint>,
        at: At,
        /// `monitor` or `counter`, for the text a constraint is reported with.
        keyword: &'static str,
    },
    /// An assumption or guarantee (its text as written is its constraint's).
    Rule {
        kind: Kind,
        label: Option<String>,
        /// A parametric constraint's parameters (`asm A10{Int(0..N) i}: …`): the constraint
        /// stands for one copy per value of each.
        params: Vec<(Type, String, At)>,
        constraint: Constraint,
    },
}

/// Binary operators, loosest first.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Op {
    Iff,
    Implies,
    Or,
    Xor,
    And,
    Eq,
    Ne,
    Lt,
    Le,
    Gt,
    Ge,
    Add,
    Sub,
    Mul,
    Div,
    Mod,
    /// `a SINCE b`: `b` held at some step up to now and `a` at every step after it.
    Since,
    /// `a TRIGGERED b`: `b` at every step since `a` last held (or ever, if it never did).
    Triggered,
}

/// An expression as written.
/// `Eq` and `Hash` compare the expression as written, positions included (the lowering keys
/// past-time operators by it).
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub enum Expr {
    Bool(bool, At),
    Number(i64, At),
    /// A variable, define, enum value, parameter, or predicate/pattern without arguments.
    Name(String, At),
    /// `name[i]…`.
    Index(String, Vec<Expr>, At),
    /// `name(args)`: a predicate, or (as a whole constraint) a pattern.
    Call(String, Vec<Expr>, At),
    Not(Box<Expr>, At),
    Neg(Box<Expr>, At),
    Next(Box<Expr>, At),
    /// `PREV(e)` / `Y(e)`: `e` at the step before (false at the first step).
    Prev(Box<Expr>, At),
    /// `H(e)` historically, `O(e)` once.
    Historically(Box<Expr>, At),
    Once(Box<Expr>, At),
    Binary(Op, Box<Expr>, Box<Expr>, At),
    /// `ite(c, a, b)` / `if c then a else b`.
    Ite(Box<Expr>, Box<Expr>, Box<Expr>, At),
    /// `forall i in {a..b}. e` / `exists …`.
    Quantified {
        all: bool,
        var: String,
        from: Box<Expr>,
        to: Box<Expr>,
        body: Box<Expr>,
        at: At,
    },
    /// `{e1, e2, …}`: the entries of an indexed define.
    List(Vec<Expr>, At),
}

impl Expr {
    /// Where the expression starts.
    pub fn at(&self) -> At {
        match self {
            Expr::Bool(_, a)
            | Expr::Number(_, a)
            | Expr::Name(_, a)
            | Expr::Index(_, _, a)
            | Expr::Call(_, _, a)
            | Expr::Not(_, a)
            | Expr::Neg(_, a)
            | Expr::Next(_, a)
            | Expr::Prev(_, a)
            | Expr::Historically(_, a)
            | Expr::Once(_, a)
            | Expr::Binary(_, _, _, a)
            | Expr::Ite(_, _, _, a)
            | Expr::List(_, a) => *a,
            Expr::Quantified { at, .. } => *at,
        }
    }
}

/// A parsed file: its module name, imports (as written) and declarations in order.
#[derive(Clone, Debug, PartialEq)]
pub struct Module {
    pub name: String,
    pub imports: Vec<(String, At)>,
    pub decls: Vec<Decl>,
}
