//! `[robot]` for continuous models: `tau`, `eta`, `mu`, the input and velocity bounds,
//! `epsilon` (checked against `b·τ`, eq. (bound)) and `progress`.

use toml::de::DeTable;

use super::ast::{ContinuousRobot, Span};
use super::limits;
use super::report::{Diagnostic, clip};
use super::value::{self, Value};
use crate::abstraction::dynamics::{CoordinateKind, model_named};

/// Keys of `[robot]` per model, besides `model`.
const UNICYCLE_KEYS: [&str; 8] = [
    "model", "tau", "eta", "mu", "v", "omega", "epsilon", "progress",
];
const DOUBLE_INTEGRATOR_KEYS: [&str; 8] = [
    "model",
    "tau",
    "eta",
    "mu",
    "acceleration",
    "velocity",
    "epsilon",
    "progress",
];

/// Most abstract states a continuous task may ask for (the grid product), so a typo in `eta`
/// is an error rather than an hour of computing.
const MAX_STATES: f64 = 20_000_000.0;

pub(crate) fn read(
    table: &DeTable<'_>,
    header: Span,
    model: &str,
    extent: (f64, f64),
) -> Result<ContinuousRobot, Diagnostic> {
    let dynamics = model_named(model).ok_or_else(|| {
        Diagnostic::new(
            header,
            format!("unknown continuous model `{}`", clip(model)),
        )
    })?;
    let (keys, what): (&[&str], &str) = match model {
        "unicycle" => (&UNICYCLE_KEYS, "in [robot] (model \"unicycle\")"),
        _ => (
            &DOUBLE_INTEGRATOR_KEYS,
            "in [robot] (model \"double-integrator\")",
        ),
    };
    value::check_keys(table, keys, what)?;
    let need = |key: &str| {
        value::get(table, key).ok_or_else(|| {
            Diagnostic::new(header, format!("[robot] has no `{key}`"))
                .note(format!("model \"{model}\" needs: {}", keys[1..].join(", ")))
        })
    };
    let tau_value = need("tau")?;
    let tau = positive(tau_value, "`tau` in [robot]")?;
    let coordinates = dynamics.coordinates();
    let inputs = dynamics.inputs();
    let eta = numbers(need("eta")?, "`eta` in [robot]", coordinates.len(), || {
        coordinates
            .iter()
            .map(|c| c.name)
            .collect::<Vec<_>>()
            .join(", ")
    })?;
    let mu = numbers(need("mu")?, "`mu` in [robot]", inputs.len(), || {
        inputs.join(", ")
    })?;
    let mut input_bounds = Vec::new();
    let mut state_bounds = vec![None; coordinates.len()];
    if model == "unicycle" {
        let v_value = need("v")?;
        let v = bounds(v_value, "`v` in [robot]")?;
        if v.0 < 0.0 {
            return Err(Diagnostic::new(
                value::span(v_value.span()),
                "`v` in [robot] must not be negative: the unicycle drives forwards",
            ));
        }
        input_bounds.push(v);
        input_bounds.push(bounds(need("omega")?, "`omega` in [robot]")?);
    } else {
        let a = bounds(need("acceleration")?, "`acceleration` in [robot]")?;
        input_bounds = vec![a, a];
        let v = bounds(need("velocity")?, "`velocity` in [robot]")?;
        for (i, c) in coordinates.iter().enumerate() {
            if c.kind == CoordinateKind::Bounded {
                state_bounds[i] = Some(v);
            }
        }
    }
    let mut states = 1.0;
    let mut internal = 1.0;
    for (i, c) in coordinates.iter().enumerate() {
        let count = match c.kind {
            CoordinateKind::Position => {
                let length = if i == 0 { extent.0 } else { extent.1 };
                (length / eta[i]).floor()
            }
            CoordinateKind::Cyclic => (std::f64::consts::TAU / eta[i]).ceil(),
            CoordinateKind::Bounded => {
                let (lo, hi) = state_bounds[i].unwrap_or((0.0, 0.0));
                ((hi - lo) / eta[i]).floor() + 1.0
            }
        };
        states *= count;
        if c.kind != CoordinateKind::Position {
            internal *= count;
        }
    }
    if states > MAX_STATES {
        return Err(Diagnostic::new(
            value::span(need("eta")?.span()),
            format!(
                "`eta` asks for {states:.0} abstract states; at most {MAX_STATES:.0} are supported"
            ),
        )
        .note(format!(
            "raise `eta` to about [{}] (a uniformly coarser grid)",
            eta.iter()
                .map(|e| format!(
                    "{:.3}",
                    e * (states / MAX_STATES).powf(1.0 / eta.len() as f64) * 1.01
                ))
                .collect::<Vec<_>>()
                .join(", ")
        )));
    }
    // As the abstraction counts them (`abstraction::continuous::state_grid`).
    let per_input: Vec<f64> = input_bounds
        .iter()
        .zip(&mu)
        .map(|(&(lo, hi), &m)| ((hi - lo) / m + 1e-9).floor() + 1.0)
        .collect();
    let mu_span = value::span(need("mu")?.span());
    let commands = limits::input_grid(mu_span, &mu, &per_input, internal)?;
    limits::integration(
        value::span(tau_value.span()),
        tau,
        crate::abstraction::dynamics::integrate::STEP,
        commands * internal,
    )?;
    let epsilon_value = need("epsilon")?;
    let epsilon = value::number(epsilon_value, "`epsilon` in [robot]")?;
    // NaN passes every comparison below silently; infinity would make every region empty.
    if !epsilon.is_finite() {
        return Err(Diagnostic::new(
            value::span(epsilon_value.span()),
            format!("`epsilon` must be a finite number of metres, not {epsilon}"),
        ));
    }
    let bounds_for_b: Vec<(f64, f64)> = state_bounds
        .iter()
        .map(|b| b.unwrap_or((0.0, 0.0)))
        .collect();
    let b = dynamics.position_speed_bound(&bounds_for_b, &input_bounds, tau);
    if epsilon < b * tau - 1e-12 {
        return Err(Diagnostic::new(
            value::span(epsilon_value.span()),
            format!(
                "`epsilon` = {epsilon} m is below b·τ = {b} m/s × {tau} s = {:.4} m",
                b * tau
            ),
        )
        .note("between two samples the robot may move b·τ; regions are inflated and deflated by ε ≥ b·τ so that formulas hold between samples (the paper's eq. (epsformula))"));
    }
    let progress = match value::get(table, "progress") {
        None => true,
        Some(v) => match v.get_ref().as_bool() {
            Some(b) => b,
            None => return Err(value::wrong_type(v, "`progress` in [robot]", "a boolean")),
        },
    };
    Ok(ContinuousRobot {
        model: model.to_string(),
        tau,
        eta,
        mu,
        input_bounds,
        state_bounds,
        epsilon,
        progress,
    })
}

fn positive(v: &Value<'_>, what: &str) -> Result<f64, Diagnostic> {
    let x = value::number(v, what)?;
    if x > 0.0 && x.is_finite() {
        Ok(x)
    } else {
        Err(Diagnostic::new(
            value::span(v.span()),
            format!("{what} must be a positive number"),
        ))
    }
}

fn numbers(
    v: &Value<'_>,
    what: &str,
    count: usize,
    names: impl Fn() -> String,
) -> Result<Vec<f64>, Diagnostic> {
    let items = value::array(v, what)?;
    if items.len() != count {
        return Err(Diagnostic::new(
            value::span(v.span()),
            format!("{what} needs {count} numbers, found {}", items.len()),
        )
        .note(format!("one per coordinate: {}", names())));
    }
    items
        .iter()
        .map(|item| positive(item, &format!("each element of {what}")))
        .collect()
}

fn bounds(v: &Value<'_>, what: &str) -> Result<(f64, f64), Diagnostic> {
    let items = value::array(v, what)?;
    let [lo, hi] = items else {
        return Err(Diagnostic::new(
            value::span(v.span()),
            format!("{what} must be `[lo, hi]`"),
        ));
    };
    let lo_n = value::number(lo, what)?;
    let hi_n = value::number(hi, what)?;
    if !(lo_n.is_finite() && hi_n.is_finite()) || lo_n > hi_n {
        return Err(Diagnostic::new(
            value::span(v.span()),
            format!("{what} must be `[lo, hi]` with lo ≤ hi"),
        ));
    }
    Ok((lo_n, hi_n))
}
