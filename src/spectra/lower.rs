//! A Spectra module (with what it imports) lowered to the game IR: its variables, and each
//! assumption and guarantee as a formula of its section, remembering the line it was written
//! on. What Spectra adds to GR(1) becomes auxiliary system variables with guarantees that
//! define them, each reported at the line that introduced it:
//!
//! - `PREV(e)` / `Y(e)`: `p` with `ini !p` and `G next(p) <-> e`;
//! - `a SINCE b`: `s` with `ini s <-> b` and `G next(s) <-> (next(b) | next(a) & s)`;
//!   `TRIGGERED`, `H` and `O` through it;
//! - a `monitor`: its variable, its constraints as guarantees; a `counter` is parsed as the
//!   monitor its semantics spell out (see the parser's `counter` module);
//! - a `pattern` instantiated by an assumption or guarantee: fresh copies of its `var`s, its
//!   initial and safety constraints as guarantees (they only track the pattern's automaton),
//!   its `GF` constraints on the side of the line that instantiates it.

use super::Fault;
use super::ast::{At, Constraint, Decl, Expr, Kind, Module, Op, Side, Temporal, Type};
use super::values::{self, Val, all, and, any, not, or};
use crate::ir::logic::{
    self, F, Formula, Game, InitRule, Labels, Origin, Origins, Owner, Part, Section, VarId,
    Variable,
};
use std::collections::HashMap;
use std::sync::Arc;

/// The largest domain of one variable (values of an `Int` range or an enumeration).
const MAX_DOMAIN: i64 = 1 << 16;
/// The most elements of one array variable.
const MAX_ELEMENTS: i64 = 1 << 12;

/// A resolved type.
#[derive(Clone, Debug)]
enum Ty {
    Bool,
    Enum(Arc<[String]>),
    /// `Int(lo..hi)`: values `0..=hi-lo` of the game variable stand for `lo..=hi`.
    Int(i64, i64),
}

/// What a name stands for.
#[derive(Clone, Debug)]
enum Sym {
    /// A variable (array elements listed row by row) and its element type and dimensions.
    Var {
        ids: Vec<usize>,
        ty: Ty,
        dims: Vec<usize>,
    },
    /// Shared, so the past-time operators in a define get one variable however often it is
    /// used ([`Lowering::past`] keys them by address).
    Define { dims: Vec<usize>, expr: Arc<Expr> },
    Predicate {
        params: Vec<(Type, String)>,
        body: Arc<Expr>,
    },
    Pattern {
        params: Vec<String>,
        vars: Vec<(Type, String, At)>,
        body: Vec<Constraint>,
    },
    /// A `type`, resolved where it is used.
    Type(Type),
}

/// The line a formula is reported at, and its text.
#[derive(Clone)]
struct Source {
    line: usize,
    text: String,
}

/// The module being lowered.
struct Lowering {
    syms: HashMap<String, Sym>,
    variables: Vec<Variable>,
    /// The value names of the enumerations and integers declared.
    labels: Labels,
    /// Each formula with the line it is reported at; `None` for what the reader adds (a
    /// past-time variable's own constraints, a pattern's bookkeeping), which no core or
    /// revision names.
    sections: HashMap<Section, Vec<(F, Option<Source>)>>,
    /// Past-time operators already given a variable, by (the expression as written, with
    /// its position, primed): the same operator at the same place, reached again through a
    /// define or a predicate called with the same arguments, gets the same variable, and two
    /// operators never share one. (Keys by address
    /// were reused by later temporaries, a parametric copy or a substituted line, and gave
    /// one line's `Y(…)` the variable of another's: HumanoidLTL_556's verdict depended on
    /// the path it was opened by.)
    past: HashMap<(Expr, bool), F>,
    /// Instances made so far of each pattern (for fresh names).
    instances: HashMap<String, usize>,
    /// The line being lowered (what its formulas are reported at), `None` while lowering
    /// what the reader adds.
    current: Option<Source>,
}

/// Local names: predicate and pattern parameters, quantified variables.
type Scope = HashMap<String, Val>;

/// The game of `module` (imported declarations first).
///
/// # Errors
/// The first name, type or expression that does not resolve, located.
pub fn lower(module: &Module) -> Result<Game, Fault> {
    let mut l = Lowering {
        syms: HashMap::new(),
        variables: Vec::new(),
        labels: Labels::new(),
        sections: HashMap::new(),
        past: HashMap::new(),
        instances: HashMap::new(),
        current: None,
    };
    // Names first (types, defines, predicates, patterns may be used before they are
    // written, as Spectra links them), then the variables and monitors that use them.
    for decl in module.decls.iter().filter(|d| !is_state(d)) {
        l.declare(decl)?;
    }
    for decl in module.decls.iter().filter(|d| is_state(d)) {
        l.declare(decl)?;
    }
    // A monitor's constraints may use any variable, monitors declared after it too.
    for decl in &module.decls {
        if let Decl::Monitor {
            name,
            body,
            keyword,
            ..
        } = decl
        {
            // Each constraint is reported at its own line inside the monitor (a monitor
            // that cannot always move is found by the line that stops it).
            for c in body {
                l.current = Some(Source {
                    line: c.at.line,
                    text: format!("{keyword} {name}: {}", c.text),
                });
                l.constraint(Kind::Guarantee, c, &Scope::new())?;
            }
        }
    }
    for decl in &module.decls {
        if let Decl::Rule {
            kind,
            label,
            params,
            constraint,
        } = decl
        {
            let text = &constraint.text;
            let names: Vec<String> = params.iter().map(|(_, n, _)| n.clone()).collect();
            for binding in l.bindings(params)? {
                let values: Vec<Expr> = binding
                    .iter()
                    .map(|&v| Expr::Number(v, constraint.at))
                    .collect();
                let copy = Constraint {
                    expr: substitute(&constraint.expr, &names, &values),
                    ..constraint.clone()
                };
                // Each copy of a parametric constraint is named by its values (`A10{i=2}`).
                let which: Vec<String> = names
                    .iter()
                    .zip(&binding)
                    .map(|(n, v)| format!("{n}={v}"))
                    .collect();
                let label = match (label, which.is_empty()) {
                    (Some(label), true) => Some(label.clone()),
                    (Some(label), false) => Some(format!("{label}{{{}}}", which.join(", "))),
                    (None, _) => None,
                };
                l.current = Some(Source {
                    line: constraint.at.line,
                    text: match label {
                        Some(label) => format!("{label}: {text}"),
                        None => text.clone(),
                    },
                });
                l.rule(*kind, &copy)?;
            }
        }
    }
    Ok(l.into_game())
}

impl Lowering {
    fn declare(&mut self, decl: &Decl) -> Result<(), Fault> {
        let (name, at, sym) = match decl {
            Decl::Var { side, ty, name, at } => {
                let (ty, dims) = self.resolve(ty)?;
                let owner = match side {
                    Side::Env => Owner::Env,
                    Side::Sys | Side::Aux => Owner::Sys,
                };
                let ids = self.new_variables(name, &ty, &dims, owner);
                (name, *at, Sym::Var { ids, ty, dims })
            }
            Decl::TypeDef { name, ty, at } => (name, *at, Sym::Type(ty.clone())),
            Decl::Define {
                name,
                dims,
                expr,
                at,
            } => {
                let dims = dims
                    .iter()
                    .map(|d| self.size(d))
                    .collect::<Result<Vec<_>, _>>()?;
                (
                    name,
                    *at,
                    Sym::Define {
                        dims,
                        expr: Arc::new(expr.clone()),
                    },
                )
            }
            Decl::Predicate {
                name,
                params,
                body,
                at,
            } => (
                name,
                *at,
                Sym::Predicate {
                    params: params.clone(),
                    body: Arc::new(body.clone()),
                },
            ),
            Decl::Pattern {
                name,
                params,
                vars,
                body,
                at,
            } => (
                name,
                *at,
                Sym::Pattern {
                    params: params.clone(),
                    vars: vars.clone(),
                    body: body.clone(),
                },
            ),
            Decl::Monitor { ty, name, at, .. } => {
                let (ty, dims) = self.resolve(ty)?;
                let ids = self.new_variables(name, &ty, &dims, Owner::Sys);
                (name, *at, Sym::Var { ids, ty, dims })
            }
            Decl::Rule { .. } => return Ok(()),
        };
        // The same `type` written twice (a file and what it imports) is one type.
        if let (Some(Sym::Type(old)), Sym::Type(new)) = (self.syms.get(name), &sym)
            && old == new
        {
            return Ok(());
        }
        if self.syms.contains_key(name) {
            return Err(Fault::at(
                at.line,
                at.column,
                format!("`{name}` is declared twice"),
            ));
        }
        self.syms.insert(name.clone(), sym);
        Ok(())
    }

    fn new_variables(&mut self, name: &str, ty: &Ty, dims: &[usize], owner: Owner) -> Vec<usize> {
        let domain = match ty {
            Ty::Bool => 2,
            Ty::Enum(values) => values.len() as u32,
            Ty::Int(lo, hi) => (hi - lo + 1) as u32,
        };
        let count: usize = dims.iter().product();
        (0..count.max(1))
            .map(|k| {
                let mut shown = name.to_string();
                let mut rest = k;
                let mut indices = Vec::new();
                for &d in dims.iter().rev() {
                    indices.push(rest % d);
                    rest /= d;
                }
                for i in indices.iter().rev() {
                    shown.push_str(&format!("[{i}]"));
                }
                self.variables.push(Variable {
                    name: shown,
                    owner,
                    domain,
                });
                let id = self.variables.len() - 1;
                match ty {
                    Ty::Bool => {}
                    Ty::Enum(values) => {
                        self.labels
                            .insert(id, values.iter().map(ToString::to_string).collect());
                    }
                    Ty::Int(lo, hi) => {
                        self.labels
                            .insert(id, (*lo..=*hi).map(|v| v.to_string()).collect());
                    }
                }
                id
            })
            .collect()
    }

    fn resolve(&self, ty: &Type) -> Result<(Ty, Vec<usize>), Fault> {
        Ok(match ty {
            Type::Boolean => (Ty::Bool, vec![]),
            Type::Enum(values) => (Ty::Enum(values.clone().into()), vec![]),
            Type::Int(lo, hi) => {
                let (lo, hi) = (self.number(lo)?, self.number(hi)?);
                if hi < lo || hi - lo >= MAX_DOMAIN {
                    let at = lo_at(ty);
                    return Err(Fault::at(
                        at.line,
                        at.column,
                        format!("Int({lo}..{hi}) must be a range of 1 to {MAX_DOMAIN} values"),
                    ));
                }
                (Ty::Int(lo, hi), vec![])
            }
            Type::Named(name, at) => match self.syms.get(name) {
                Some(Sym::Type(t)) if !matches!(t, Type::Named(n, _) if n == name) => {
                    self.resolve(t)?
                }
                _ => {
                    return Err(Fault::at(
                        at.line,
                        at.column,
                        format!("no type named `{name}`"),
                    ));
                }
            },
            Type::Array(inner, dims) => {
                let (t, mut sizes) = self.resolve(inner)?;
                // A typedef's own dimensions come after the declaration's.
                let mut outer = dims
                    .iter()
                    .map(|d| self.size(d))
                    .collect::<Result<Vec<_>, _>>()?;
                outer.append(&mut sizes);
                (t, outer)
            }
        })
    }

    fn size(&self, e: &Expr) -> Result<usize, Fault> {
        let n = self.number(e)?;
        let at = e.at();
        if !(1..=MAX_ELEMENTS).contains(&n) {
            return Err(Fault::at(
                at.line,
                at.column,
                format!("an array size must be 1 to {MAX_ELEMENTS}, not {n}"),
            ));
        }
        Ok(n as usize)
    }

    /// A constant integer expression (defines of constants allowed).
    fn number(&self, e: &Expr) -> Result<i64, Fault> {
        let at = e.at();
        let mut scratch = Lowering {
            syms: self.syms.clone(),
            variables: self.variables.clone(),
            labels: Labels::new(),
            sections: HashMap::new(),
            past: HashMap::new(),
            instances: HashMap::new(),
            current: self.current.clone(),
        };
        scratch
            .value(e, &Scope::new(), false)?
            .constant()
            .ok_or_else(|| Fault::at(at.line, at.column, "expected a constant number"))
    }

    /// Every assignment of values to a parametric constraint's parameters, in order (one,
    /// empty, for a constraint without parameters). A parameter is an `Int(a..b)`.
    fn bindings(&self, params: &[(Type, String, At)]) -> Result<Vec<Vec<i64>>, Fault> {
        let mut out: Vec<Vec<i64>> = vec![vec![]];
        for (ty, _, at) in params {
            let Type::Int(lo, hi) = ty else {
                return Err(Fault::at(
                    at.line,
                    at.column,
                    "a parameter of a parametric constraint is read only as an `Int(a..b)`",
                ));
            };
            let (lo, hi) = (self.number(lo)?, self.number(hi)?);
            if hi < lo || hi - lo >= 4096 || out.len() * ((hi - lo + 1) as usize) > 4096 {
                return Err(Fault::at(
                    at.line,
                    at.column,
                    "a parametric constraint of more than 4,096 copies (or an empty range)",
                ));
            }
            out = out
                .into_iter()
                .flat_map(|b| {
                    (lo..=hi).map(move |v| {
                        let mut b = b.clone();
                        b.push(v);
                        b
                    })
                })
                .collect();
        }
        Ok(out)
    }

    fn push(&mut self, section: Section, f: F) {
        let source = self.current.clone();
        self.sections.entry(section).or_default().push((f, source));
    }

    /// One assumption or guarantee: a pattern instance, or a constraint.
    fn rule(&mut self, kind: Kind, c: &Constraint) -> Result<(), Fault> {
        if let Expr::Call(name, args, at) = &c.expr
            && let Some(Sym::Pattern { params, vars, body }) = self.syms.get(name).cloned()
        {
            // A pattern is a whole constraint: Spectra ignores a `G` or `GF` written before it.
            return self.instantiate(kind, name, &params, &vars, &body, args, *at);
        }
        self.constraint(kind, c, &Scope::new())
    }

    #[allow(clippy::too_many_arguments)]
    fn instantiate(
        &mut self,
        kind: Kind,
        name: &str,
        params: &[String],
        vars: &[(Type, String, At)],
        body: &[Constraint],
        args: &[Expr],
        at: At,
    ) -> Result<(), Fault> {
        if params.len() != args.len() {
            return Err(Fault::at(
                at.line,
                at.column,
                format!(
                    "the pattern `{name}` takes {} arguments, not {}",
                    params.len(),
                    args.len()
                ),
            ));
        }
        let count = self.instances.entry(name.to_string()).or_insert(0);
        *count += 1;
        let instance = format!("{name}#{count}");
        // Parameters are substituted as expressions, so `next(p)` means `next(arg)`.
        let substituted: Vec<Constraint> = body
            .iter()
            .map(|c| Constraint {
                temporal: c.temporal,
                expr: substitute(&c.expr, params, args),
                at: c.at,
                text: c.text.clone(),
            })
            .collect();
        // A pattern with a `GF` is that goal: its other constraints only keep its local
        // variables (Dwyer's patterns are monitors of one value each step), so they are the
        // reader's, and the instantiating line is reported once, for the goal.
        let has_goal = body
            .iter()
            .any(|c| c.temporal == Temporal::AlwaysEventually);
        let line = self.current.clone();
        let mut locals = self.syms.clone();
        for (ty, var, _) in vars {
            let (t, dims) = self.resolve(ty)?;
            let ids = self.new_variables(&format!("{instance}.{var}"), &t, &dims, Owner::Sys);
            locals.insert(var.clone(), Sym::Var { ids, ty: t, dims });
        }
        let outer = std::mem::replace(&mut self.syms, locals);
        let result = substituted.iter().try_for_each(|c| {
            let goal = c.temporal == Temporal::AlwaysEventually;
            let side = if goal { kind } else { Kind::Guarantee };
            self.current = if goal || !has_goal {
                line.clone()
            } else {
                None
            };
            self.constraint(side, c, &Scope::new())
        });
        self.current = line;
        self.syms = outer;
        result
    }

    fn constraint(&mut self, kind: Kind, c: &Constraint, scope: &Scope) -> Result<(), Fault> {
        let f = self.value(&c.expr, scope, false)?.boolean(c.expr.at())?;
        if c.temporal == Temporal::Initial && mentions_next(&f) {
            // Spectra's type check misses a `next` hidden in an expression, and its solver
            // then quantifies the primed copy away by accident; an initial constraint has
            // no next state, so it is refused here.
            return Err(Fault::at(
                c.at.line,
                c.at.column,
                "`next` in an initial constraint (one without `G` or `GF`): the initial state has no next state; write `G` before it if it is meant for every step",
            ));
        }
        // An initial assumption that reads system variables (through a define or a
        // predicate, which Spectra's type check does not look into) is what Spectra's
        // initial test `∀x. θe → ∃y. θs ∧ W` makes of it: the system variables are free in
        // `θe`, so it constrains the inputs as `∃y. θe` does (docs/SPECTRA.md).
        let f = if kind == Kind::Assumption && c.temporal == Temporal::Initial {
            self.projected_on_inputs(f, c.at)?
        } else {
            f
        };
        if kind == Kind::Assumption && c.temporal == Temporal::Always {
            // The environment moves first and cannot see the system's next move, so an
            // assumption may read only the environment's next values; Spectra's type check
            // misses a `next` hidden in a define or predicate and its solver then leaves the
            // primed copy free, so such an assumption is refused here.
            let variables = &self.variables;
            if let Some(v) = first_next(&f, |v| variables[v].owner != Owner::Env) {
                return Err(Fault::at(
                    c.at.line,
                    c.at.column,
                    format!(
                        "this assumption reads `next({})`, the next value of a system variable: the environment moves before the system, so an assumption may read only the environment's next values; make it a guarantee or drop the `next`",
                        self.variables[v].name
                    ),
                ));
            }
        }
        // A goal over a step (`GF` of something with `next`, through a define or a
        // predicate) is read through a helper, as Spectra does: `ini !a`,
        // `G next(a) <-> f`, and the goal `GF a`.
        let f = if c.temporal == Temporal::AlwaysEventually && mentions_next(&f) {
            let n = self.variables.len();
            self.variables.push(Variable::boolean(
                format!("step#{n}@{}", c.at.line),
                Owner::Sys,
            ));
            self.push(Section::SysInit, not(Formula::bit(n, false)));
            self.push(Section::SysSafety, Formula::iff(Formula::bit(n, true), f));
            Formula::bit(n, false)
        } else {
            f
        };
        let section = match (kind, c.temporal) {
            (Kind::Assumption, Temporal::Initial) => Section::EnvInit,
            (Kind::Assumption, Temporal::Always) => Section::EnvSafety,
            (Kind::Assumption, Temporal::AlwaysEventually) => Section::EnvLiveness,
            (Kind::Guarantee, Temporal::Initial) => Section::SysInit,
            (Kind::Guarantee, Temporal::Always) => Section::SysSafety,
            (Kind::Guarantee, Temporal::AlwaysEventually) => Section::SysLiveness,
        };
        self.push(section, f);
        Ok(())
    }

    /// `∃y. f` over the non-input variables `f` reads, by cases (at most
    /// [`MAX_PROJECTED_CASES`] valuations of them).
    fn projected_on_inputs(&self, f: F, at: At) -> Result<F, Fault> {
        let read = reads(&f, |v| self.variables[v].owner != Owner::Env);
        let cases: u64 = read
            .iter()
            .map(|&v| u64::from(self.variables[v].domain))
            .product();
        if cases > MAX_PROJECTED_CASES {
            return Err(Fault::at(
                at.line,
                at.column,
                format!(
                    "this initial assumption reads system variables with {cases} valuations; an initial assumption may read only the environment's variables (Spectra reads it as \"some valuation of them satisfies it\", which is read here by cases, up to {MAX_PROJECTED_CASES})"
                ),
            ));
        }
        let mut f = f;
        for var in read {
            let alternatives: Vec<F> = (0..self.variables[var].domain)
                .map(|k| assign(&f, var, k))
                .collect();
            f = alternatives
                .into_iter()
                .reduce(or)
                .unwrap_or_else(|| Formula::constant(false));
        }
        Ok(f)
    }

    /// The value of `e` (its next-state copy when `primed`).
    fn value(&mut self, e: &Expr, scope: &Scope, primed: bool) -> Result<Val, Fault> {
        let fault = |at: At, m: String| Fault::at(at.line, at.column, m);
        Ok(match e {
            Expr::Bool(b, _) => Val::Bool(Formula::constant(*b)),
            Expr::Number(n, _) => Val::int(*n),
            Expr::Name(name, at) => {
                if let Some(v) = scope.get(name) {
                    return Ok(v.clone());
                }
                match self.syms.get(name).cloned() {
                    Some(Sym::Var { ids, ty, dims }) if dims.is_empty() => {
                        variable(ids[0], &ty, primed)
                    }
                    Some(Sym::Var { .. }) => {
                        return Err(fault(
                            *at,
                            format!("`{name}` is an array: index it, `{name}[0]`"),
                        ));
                    }
                    Some(Sym::Define { dims, expr }) if dims.is_empty() => {
                        self.value(&expr, &Scope::new(), primed)?
                    }
                    Some(Sym::Predicate { params, body }) if params.is_empty() => {
                        self.value(&body, &Scope::new(), primed)?
                    }
                    Some(Sym::Pattern { .. }) => {
                        return Err(fault(
                            *at,
                            format!(
                                "the pattern `{name}` is a whole assumption or guarantee, not part of a formula"
                            ),
                        ));
                    }
                    Some(_) => return Err(not_a_value(name, *at)),
                    None => Val::Label(name.clone()),
                }
            }
            Expr::Index(name, index, at) => {
                let (elements, dims) = match self.syms.get(name).cloned() {
                    Some(Sym::Var { ids, ty, dims }) => (
                        ids.iter()
                            .map(|&id| variable(id, &ty, primed))
                            .collect::<Vec<_>>(),
                        dims,
                    ),
                    Some(Sym::Define { dims, expr }) if matches!(*expr, Expr::List(..)) => {
                        let Expr::List(items, _) = &*expr else {
                            unreachable!()
                        };
                        let mut vals = Vec::new();
                        for item in items {
                            vals.push(self.value(item, &Scope::new(), primed)?);
                        }
                        (vals, dims)
                    }
                    _ => return Err(fault(*at, format!("`{name}` is not an array"))),
                };
                if index.len() != dims.len() {
                    return Err(fault(
                        *at,
                        format!(
                            "`{name}` has {} dimensions, indexed by {}",
                            dims.len(),
                            index.len()
                        ),
                    ));
                }
                // The flat position as cases of the indices.
                let mut flat: Vec<(i64, F)> = vec![(0, Formula::constant(true))];
                for (i, d) in index.iter().zip(&dims) {
                    let Val::Int(cases) = self.value(i, scope, primed)? else {
                        return Err(fault(i.at(), "an array index must be a number".into()));
                    };
                    let mut next = Vec::new();
                    for (base, fb) in &flat {
                        for (k, fk) in &cases {
                            if (0..*d as i64).contains(k) {
                                next.push((base * *d as i64 + k, and(fb.clone(), fk.clone())));
                            }
                        }
                    }
                    flat = next;
                }
                if flat.is_empty() {
                    return Err(fault(
                        *at,
                        format!("every index of `{name}` here is out of its range"),
                    ));
                }
                select(
                    flat.into_iter()
                        .map(|(k, f)| (f, elements[k as usize].clone()))
                        .collect(),
                    *at,
                )?
            }
            Expr::Call(name, args, at) => {
                let Some(Sym::Predicate { params, body }) = self.syms.get(name).cloned() else {
                    return Err(fault(*at, format!("no predicate named `{name}`")));
                };
                if params.len() != args.len() {
                    return Err(fault(
                        *at,
                        format!(
                            "`{name}` takes {} arguments, not {}",
                            params.len(),
                            args.len()
                        ),
                    ));
                }
                // A predicate is a macro, as in Spectra: its arguments are substituted for its
                // parameters (an array argument too, so `tasks[0]` names its element).
                let names: Vec<String> = params.iter().map(|(_, p)| p.clone()).collect();
                let args: Vec<Expr> = args.iter().map(|a| bound(a, scope)).collect();
                let body = substitute(&body, &names, &args);
                self.value(&body, scope, primed)?
            }
            Expr::Not(a, at) => Val::Bool(not(self.value(a, scope, primed)?.boolean(*at)?)),
            Expr::Neg(a, at) => match self.value(a, scope, primed)? {
                Val::Int(cases) => Val::Int(cases.into_iter().map(|(v, f)| (-v, f)).collect()),
                _ => return Err(fault(*at, "`-` needs a number".into())),
            },
            Expr::Next(a, at) => {
                if primed {
                    return Err(fault(
                        *at,
                        "`next` inside `next`: a GR(1) step sees one step ahead only".into(),
                    ));
                }
                self.value(a, scope, true)?
            }
            Expr::Prev(a, at) => self.past(e, scope.is_empty(), primed, *at, |l| {
                let now = l.value(a, scope, false)?.boolean(*at)?;
                Ok((Formula::constant(false), now, None))
            })?,
            // `O a = TRUE SINCE a`, `H a = !O !a`, `a TRIGGERED b = !(!a SINCE !b)`: each
            // its own variable, keyed by its own expression.
            Expr::Once(a, at) => self.past(e, scope.is_empty(), primed, *at, |l| {
                let now = l.value(a, scope, false)?.boolean(*at)?;
                let next = l.value(a, scope, true)?.boolean(*at)?;
                Ok((now, next, Some(Formula::constant(true))))
            })?,
            Expr::Historically(a, at) => {
                let once_not = self.past(e, scope.is_empty(), primed, *at, |l| {
                    let now = not(l.value(a, scope, false)?.boolean(*at)?);
                    let next = not(l.value(a, scope, true)?.boolean(*at)?);
                    Ok((now, next, Some(Formula::constant(true))))
                })?;
                Val::Bool(not(once_not.boolean(*at)?))
            }
            Expr::Binary(Op::Triggered, a, b, at) => {
                let since_not = self.past(e, scope.is_empty(), primed, *at, |l| {
                    let b_now = not(l.value(b, scope, false)?.boolean(*at)?);
                    let a_next = not(l.value(a, scope, true)?.boolean(*at)?);
                    let b_next = not(l.value(b, scope, true)?.boolean(*at)?);
                    Ok((b_now, b_next, Some(a_next)))
                })?;
                Val::Bool(not(since_not.boolean(*at)?))
            }
            Expr::Binary(Op::Since, a, b, at) => {
                self.past(e, scope.is_empty(), primed, *at, |l| {
                    let b_now = l.value(b, scope, false)?.boolean(*at)?;
                    let a_next = l.value(a, scope, true)?.boolean(*at)?;
                    let b_next = l.value(b, scope, true)?.boolean(*at)?;
                    Ok((b_now, b_next, Some(a_next)))
                })?
            }
            Expr::Binary(op, a, b, at) => {
                let (x, y) = (self.value(a, scope, primed)?, self.value(b, scope, primed)?);
                binary(*op, x, y, *at)?
            }
            Expr::Ite(c, a, b, at) => {
                let c = self.value(c, scope, primed)?.boolean(*at)?;
                let (x, y) = (self.value(a, scope, primed)?, self.value(b, scope, primed)?);
                select(vec![(c.clone(), x), (not(c), y)], *at)?
            }
            Expr::Quantified {
                all: every,
                var,
                from,
                to,
                body,
                at,
            } => {
                let (lo, hi) = (self.number(from)?, self.number(to)?);
                if hi - lo >= MAX_ELEMENTS {
                    return Err(fault(
                        *at,
                        format!("a quantifier over more than {MAX_ELEMENTS} values"),
                    ));
                }
                let mut parts = Vec::new();
                for k in lo..=hi {
                    let mut inner = scope.clone();
                    inner.insert(var.clone(), Val::int(k));
                    parts.push(self.value(body, &inner, primed)?.boolean(*at)?);
                }
                Val::Bool(if *every { all(parts) } else { any(parts) })
            }
            Expr::List(_, at) => {
                return Err(fault(*at, "a list `{…}` only defines an array".into()));
            }
        })
    }

    /// A past-time operator's auxiliary Boolean `s` (one per operator, or per use when not
    /// `shared`): `init` gives
    /// `ini s <-> init`, and the step `G next(s) <-> (b' | a' & s)` when `a'` is given, else
    /// `G next(s) <-> b'` (`PREV`). Its value is `s` (or `next(s)`).
    fn past(
        &mut self,
        e: &Expr,
        shared: bool,
        primed: bool,
        at: At,
        parts: impl FnOnce(&mut Self) -> Result<(F, F, Option<F>), Fault>,
    ) -> Result<Val, Fault> {
        // Under a quantifier the operator depends on the bound values: one variable per use.
        let key = shared.then(|| (e.clone(), primed));
        if let Some(f) = key.as_ref().and_then(|k| self.past.get(k)) {
            return Ok(Val::Bool(f.clone()));
        }
        if primed {
            return Err(Fault::at(
                at.line,
                at.column,
                "a past-time operator inside `next` is not read yet: move `next` inside it",
            ));
        }
        let (init, step, keep) = parts(self)?;
        if mentions_next(&init) {
            return Err(Fault::at(
                at.line,
                at.column,
                "a past-time operator over `next` has no value at the first step: move `next` outside it",
            ));
        }
        let n = self.variables.len();
        self.variables.push(Variable::boolean(
            format!("past#{n}@{}", at.line),
            Owner::Sys,
        ));
        let (now, next) = (Formula::bit(n, false), Formula::bit(n, true));
        // The variable's own constraints are the reader's (always total: one value each
        // step), reported through the line that reads it, never as lines of their own.
        let held = match keep {
            Some(a_next) => or(step, and(a_next, now.clone())),
            None => step,
        };
        let line = self.current.take();
        self.push(Section::SysInit, Formula::iff(now.clone(), init));
        self.push(Section::SysSafety, Formula::iff(next, held));
        self.current = line;
        if let Some(key) = key {
            self.past.insert(key, now.clone());
        }
        Ok(Val::Bool(now))
    }

    fn into_game(self) -> Game {
        let mut game = Game {
            variables: self.variables,
            env_init: vec![],
            sys_init: vec![],
            env_safety: vec![],
            sys_safety: vec![],
            env_liveness: vec![],
            sys_liveness: vec![],
            motion: None,
            init_rule: InitRule::Slugs,
            labels: self.labels,
            origins: Origins::new(),
        };
        let mut sections = self.sections;
        for section in Section::ALL {
            for (index, (f, source)) in sections
                .remove(&section)
                .unwrap_or_default()
                .into_iter()
                .enumerate()
            {
                match section {
                    Section::EnvInit => game.env_init.push(f),
                    Section::SysInit => game.sys_init.push(f),
                    Section::EnvSafety => game.env_safety.push(f),
                    Section::SysSafety => game.sys_safety.push(f),
                    Section::EnvLiveness => game.env_liveness.push(f),
                    Section::SysLiveness => game.sys_liveness.push(f),
                }
                if let Some(source) = source {
                    game.origins.insert(
                        Part { section, index },
                        Origin {
                            line: source.line,
                            text: source.text,
                        },
                    );
                }
            }
        }
        // Each variable's next value stays in its type, a constraint of its owner (as Spectra
        // adds one to the owner's transitions); the initial positions are already kept in
        // range by the engine. Added by the reader, so with no line of the file.
        for (id, v) in game.variables.iter().enumerate() {
            if v.domain.is_power_of_two() {
                continue;
            }
            let in_range = Formula::is_in(id, true, (0..v.domain).collect());
            match v.owner {
                Owner::Env => game.env_safety.push(in_range),
                _ => game.sys_safety.push(in_range),
            }
        }
        game
    }
}

/// The value of a game variable of type `ty`.
fn variable(id: usize, ty: &Ty, primed: bool) -> Val {
    match ty {
        Ty::Bool => Val::Bool(Formula::bit(id, primed)),
        Ty::Enum(values) => Val::Enum(
            values.clone(),
            (0..values.len())
                .map(|k| (k, Formula::is_in(id, primed, vec![k as u32])))
                .collect(),
        ),
        Ty::Int(lo, hi) => Val::Int(
            (0..=(hi - lo))
                .map(|k| (lo + k, Formula::is_in(id, primed, vec![k as u32])))
                .collect(),
        ),
    }
}

/// One of several values, each `when` its condition holds (conditions exclude each other).
fn select(choices: Vec<(F, Val)>, at: At) -> Result<Val, Fault> {
    match choices.first().map(|(_, v)| v.clone()) {
        None => Ok(Val::Bool(Formula::constant(false))),
        Some(Val::Bool(_)) => {
            let mut terms = Vec::new();
            for (c, v) in choices {
                terms.push(and(c, v.boolean(at)?));
            }
            Ok(Val::Bool(any(terms)))
        }
        Some(Val::Enum(values, _)) => {
            let mut by: Vec<Vec<F>> = vec![Vec::new(); values.len()];
            for (c, v) in choices {
                let Val::Enum(_, cases) = v else {
                    return Err(mixed(at));
                };
                for (k, f) in cases {
                    by[k].push(and(c.clone(), f));
                }
            }
            Ok(Val::Enum(
                values,
                by.into_iter()
                    .enumerate()
                    .map(|(k, fs)| (k, any(fs)))
                    .collect(),
            ))
        }
        Some(Val::Int(_)) => {
            let mut by: std::collections::BTreeMap<i64, Vec<F>> = Default::default();
            for (c, v) in choices {
                let Val::Int(cases) = v else {
                    return Err(mixed(at));
                };
                for (k, f) in cases {
                    by.entry(k).or_default().push(and(c.clone(), f));
                }
            }
            Ok(Val::Int(
                by.into_iter().map(|(k, fs)| (k, any(fs))).collect(),
            ))
        }
        Some(Val::Label(l)) => Err(not_a_value(&l, at)),
    }
}

/// A binary operator on two values.
fn binary(op: Op, x: Val, y: Val, at: At) -> Result<Val, Fault> {
    let fault = |m: String| Fault::at(at.line, at.column, m);
    match op {
        Op::Iff | Op::Implies | Op::Or | Op::Xor | Op::And => {
            let (a, b) = (x.boolean(at)?, y.boolean(at)?);
            Ok(Val::Bool(match op {
                Op::Iff => Formula::iff(a, b),
                Op::Implies => or(not(a), b),
                Op::Or => or(a, b),
                Op::Xor => Formula::xor(a, b),
                _ => and(a, b),
            }))
        }
        Op::Add | Op::Sub | Op::Mul | Op::Div | Op::Mod => match (x, y) {
            (Val::Int(a), Val::Int(b)) => Ok(Val::Int(values::arithmetic(op, &a, &b, at)?)),
            _ => Err(fault("arithmetic needs numbers".into())),
        },
        Op::Eq | Op::Ne | Op::Lt | Op::Le | Op::Gt | Op::Ge => {
            let equal = match (x, y) {
                (Val::Bool(a), Val::Bool(b)) if matches!(op, Op::Eq | Op::Ne) => Formula::iff(a, b),
                (Val::Int(a), Val::Int(b)) => return Ok(Val::Bool(values::compare(op, &a, &b))),
                (Val::Enum(values, cases), Val::Label(l))
                | (Val::Label(l), Val::Enum(values, cases))
                    if matches!(op, Op::Eq | Op::Ne) =>
                {
                    let Some(k) = values.iter().position(|v| *v == l) else {
                        return Err(fault(format!(
                            "`{l}` is not a value of this variable's type {{{}}}",
                            values.join(", ")
                        )));
                    };
                    cases
                        .into_iter()
                        .find(|(i, _)| *i == k)
                        .map_or_else(|| Formula::constant(false), |(_, f)| f)
                }
                // Values of one enumeration are ordered as written (`s0 <= s1`).
                (Val::Enum(va, a), Val::Enum(vb, b))
                    if va == vb && !matches!(op, Op::Eq | Op::Ne) =>
                {
                    let index = |cases: Vec<(usize, F)>| -> Vec<(i64, F)> {
                        cases.into_iter().map(|(k, f)| (k as i64, f)).collect()
                    };
                    return Ok(Val::Bool(values::compare(op, &index(a), &index(b))));
                }
                (Val::Enum(va, a), Val::Enum(vb, b)) if matches!(op, Op::Eq | Op::Ne) => {
                    let mut terms = Vec::new();
                    for (i, fa) in &a {
                        for (j, fb) in &b {
                            if va[*i] == vb[*j] {
                                terms.push(and(fa.clone(), fb.clone()));
                            }
                        }
                    }
                    any(terms)
                }
                (Val::Label(a), Val::Label(b)) if matches!(op, Op::Eq | Op::Ne) => {
                    Formula::constant(a == b)
                }
                (Val::Label(l), _) | (_, Val::Label(l)) => {
                    return Err(fault(format!("no variable, define or value named `{l}`")));
                }
                _ => {
                    return Err(fault(
                        "these two cannot be compared (different types)".into(),
                    ));
                }
            };
            Ok(Val::Bool(if op == Op::Ne { not(equal) } else { equal }))
        }
        Op::Since | Op::Triggered => Err(fault("a past-time operator here is not read yet".into())),
    }
}

/// `e` with each parameter `params[i]` (a name) replaced by the expression `args[i]`.
fn substitute(e: &Expr, params: &[String], args: &[Expr]) -> Expr {
    let s = |x: &Expr| Box::new(substitute(x, params, args));
    match e {
        Expr::Name(n, _) => match params.iter().position(|p| p == n) {
            Some(i) => args[i].clone(),
            None => e.clone(),
        },
        Expr::Bool(..) | Expr::Number(..) => e.clone(),
        Expr::Index(n, ix, at) => {
            // An array parameter bound to an array's name indexes that array.
            let name = match params.iter().position(|p| p == n).map(|i| &args[i]) {
                Some(Expr::Name(array, _)) => array.clone(),
                _ => n.clone(),
            };
            Expr::Index(
                name,
                ix.iter().map(|x| substitute(x, params, args)).collect(),
                *at,
            )
        }
        Expr::Call(n, xs, at) => Expr::Call(
            n.clone(),
            xs.iter().map(|x| substitute(x, params, args)).collect(),
            *at,
        ),
        Expr::Not(a, at) => Expr::Not(s(a), *at),
        Expr::Neg(a, at) => Expr::Neg(s(a), *at),
        Expr::Next(a, at) => Expr::Next(s(a), *at),
        Expr::Prev(a, at) => Expr::Prev(s(a), *at),
        Expr::Historically(a, at) => Expr::Historically(s(a), *at),
        Expr::Once(a, at) => Expr::Once(s(a), *at),
        Expr::Binary(op, a, b, at) => Expr::Binary(*op, s(a), s(b), *at),
        Expr::Ite(c, a, b, at) => Expr::Ite(s(c), s(a), s(b), *at),
        Expr::Quantified {
            all,
            var,
            from,
            to,
            body,
            at,
        } => Expr::Quantified {
            all: *all,
            var: var.clone(),
            from: s(from),
            to: s(to),
            body: s(body),
            at: *at,
        },
        Expr::List(xs, at) => Expr::List(
            xs.iter().map(|x| substitute(x, params, args)).collect(),
            *at,
        ),
    }
}

/// Where an `Int(..)` type's bounds start.
fn lo_at(ty: &Type) -> At {
    match ty {
        Type::Int(lo, _) => lo.at(),
        _ => At::default(),
    }
}

/// Whether a declaration makes game variables (so it is declared after the names it uses).
fn is_state(decl: &Decl) -> bool {
    matches!(decl, Decl::Var { .. } | Decl::Monitor { .. })
}

/// A name that stands for something other than a value (a type, a pattern with arguments).
fn not_a_value(name: &str, at: At) -> Fault {
    Fault::at(at.line, at.column, format!("`{name}` is not a value here"))
}

/// The branches of an `ite` or an array's elements of different types.
fn mixed(at: At) -> Fault {
    Fault::at(at.line, at.column, "the choices have different types")
}

/// `e` with the caller's constant parameters and quantified variables (`scope`) written in
/// as numbers, so a substituted argument does not depend on the caller's scope.
fn bound(e: &Expr, scope: &Scope) -> Expr {
    let constants: Vec<(String, i64)> = scope
        .iter()
        .filter_map(|(n, v)| v.constant().map(|k| (n.clone(), k)))
        .collect();
    let names: Vec<String> = constants.iter().map(|(n, _)| n.clone()).collect();
    let numbers: Vec<Expr> = constants
        .iter()
        .map(|&(_, k)| Expr::Number(k, e.at()))
        .collect();
    substitute(e, &names, &numbers)
}

/// Most valuations of the system variables an initial assumption reads
/// ([`Lowering::projected_on_inputs`]).
const MAX_PROJECTED_CASES: u64 = 4096;

/// `f` with the current value of `var` set to `value` (shared nodes rewritten once).
fn assign(f: &F, var: VarId, value: u32) -> F {
    fn go(f: &F, var: VarId, value: u32, memo: &mut HashMap<usize, F>) -> F {
        let key = Arc::as_ptr(f) as usize;
        if let Some(g) = memo.get(&key) {
            return g.clone();
        }
        let g = match &**f {
            Formula::In {
                var: v,
                primed: false,
                values,
            } if *v == var => Formula::constant(values.contains(&value)),
            Formula::Const(_) | Formula::In { .. } => f.clone(),
            Formula::Not(a) => not(go(a, var, value, memo)),
            Formula::And(a, b) => and(go(a, var, value, memo), go(b, var, value, memo)),
            Formula::Or(a, b) => or(go(a, var, value, memo), go(b, var, value, memo)),
            Formula::Xor(a, b) => Arc::new(Formula::Xor(
                go(a, var, value, memo),
                go(b, var, value, memo),
            )),
            Formula::Iff(a, b) => Formula::iff(go(a, var, value, memo), go(b, var, value, memo)),
        };
        memo.insert(key, g.clone());
        g
    }
    go(f, var, value, &mut HashMap::new())
}

/// The variables among those `wanted` picks whose current value `f` reads, in first-read order.
fn reads(f: &F, wanted: impl Fn(VarId) -> bool) -> Vec<VarId> {
    let mut found = Vec::new();
    logic::for_each_leaf(f, |var, primed| {
        if !primed && wanted(var) && !found.contains(&var) {
            found.push(var);
        }
    });
    found
}

/// Whether `f` reads a next-state copy (each shared node visited once).
fn mentions_next(f: &F) -> bool {
    first_next(f, |_| true).is_some()
}

/// A variable whose next-state copy `f` reads among those `wanted` picks.
fn first_next(f: &F, wanted: impl Fn(VarId) -> bool) -> Option<VarId> {
    let mut found = None;
    logic::for_each_leaf(f, |var, primed| {
        if found.is_none() && primed && wanted(var) {
            found = Some(var);
        }
    });
    found
}
