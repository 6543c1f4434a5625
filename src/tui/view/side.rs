//! The right-hand panels: the revisions (accepted ones and this round's proposals, with
//! their explanations and, expanded, their formulas), the current step of the execution (the
//! counterstrategy's, or a realizable task's controller's), the play modes, and the error
//! panel when the file does not parse. The why view ([`super::why`]) takes the
//! place of the first two while it is open.

use crate::strategy::trace::Ending;
use crate::strategy::words::{self, inputs_label};
use crate::tui::analysis::{ControllerRun, ControllerStep};
use crate::tui::app::App;
use crate::tui::theme::Role;
use ratatui::Frame;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Borders, Paragraph, Wrap};

/// The execution panel without an execution.
const NO_EXECUTION: &str = "no execution to show";

pub fn draw(frame: &mut Frame<'_>, app: &App, area: Rect) {
    let error_height = if app.error.is_some() { 9 } else { 0 };
    let lower = if app.cursor.is_some() {
        cell_panel(app)
    } else if app.play.is_some() {
        play_panel(app)
    } else if app.drive.is_some() {
        drive_panel(app)
    } else {
        trace_panel(app)
    };
    // The lower panel grows to its wrapped content (at least 9 rows), leaving the revisions
    // at least 6: a long step is not cut off.
    let room = area.height.saturating_sub(error_height + 6);
    let lower_height = lower.rows(area.width).clamp(9.min(room), room.max(1));
    let [revisions, trace, error] = Layout::vertical([
        Constraint::Min(6),
        Constraint::Length(lower_height),
        Constraint::Length(error_height),
    ])
    .areas(area);
    if app.why_shown().is_some() {
        super::why::draw(frame, app, revisions.union(trace));
    } else {
        draw_revisions(frame, app, revisions);
        lower.draw(frame, app, trace);
    }
    if let Some(e) = &app.error {
        frame.render_widget(
            Paragraph::new(e.as_str())
                .style(app.theme.style(Role::Error))
                .wrap(Wrap { trim: false })
                .block(Block::default().borders(Borders::ALL).title(" error ")),
            error,
        );
    }
}

fn draw_revisions(frame: &mut Frame<'_>, app: &App, area: Rect) {
    let t = &app.theme;
    let mut lines: Vec<Line<'_>> = Vec::new();
    let entries = app.entries();
    // Guarantees dropped in the why view: what the robot no longer promises.
    for w in &app.weakened {
        lines.push(Line::styled(
            format!(
                "[d] dropped line {} ({} #{}): {}",
                w.line,
                w.section,
                w.index + 1,
                w.formula
            ),
            t.style(Role::Selected),
        ));
    }
    if entries.is_empty() {
        let text = match &app.analysis {
            Some(a) if a.report.realizable => crate::session::words::outcome(
                true,
                a.report.vacuous,
                app.accepted.is_empty() && app.weakened.is_empty(),
            ),
            Some(a) => a
                .why_no_revisions
                .as_deref()
                .unwrap_or(crate::session::NONE_FOUND),
            None => "",
        };
        lines.push(Line::styled(text, t.style(Role::Chrome)));
    }
    if app.analysis.as_ref().is_some_and(|a| a.why.is_some()) {
        lines.push(Line::styled(
            "y: why it fails (who is to blame, the lines at fault)",
            t.style(Role::Title),
        ));
    }
    // The rows (of the wrapped text) where the selected entry starts and ends, to scroll it
    // into view.
    let inner_width = area.width.saturating_sub(2).max(1);
    let rows_of = |lines: &[Line<'_>]| super::wrapped_rows(lines, inner_width);
    let mut selected_rows = (0, 0);
    for (i, e) in entries.iter().enumerate() {
        if i == app.selected {
            selected_rows.0 = rows_of(&lines);
        }
        // The decision reads without colour: `[x]` accepted, `[ ]` open, and `[-]` with the
        // word for rejected (no checkbox convention says it).
        let (mark, decision) = match (e.accepted, e.rejected) {
            (true, _) => ("[x]", ""),
            (false, true) => ("[-]", ", rejected"),
            (false, false) => ("[ ]", ""),
        };
        let cause = match e.proposal.cause {
            crate::revision::Cause::Deadlock => "deadlock",
            crate::revision::Cause::Livelock => "livelock",
            crate::revision::Cause::Mined => "mined",
        };
        let mut style = if e.accepted {
            t.style(Role::Accepted)
        } else if e.rejected {
            t.style(Role::Chrome)
        } else {
            t.style(Role::Title)
        };
        if i == app.selected {
            style = style.patch(t.style(Role::Selected));
        }
        lines.push(Line::from(vec![
            Span::styled(format!("{mark} {cause}{decision}: "), style),
            Span::styled(e.proposal.explanation.clone(), style),
        ]));
        if i == app.selected && app.expanded {
            for r in &e.proposal.revisions {
                let (table, key) = r.kind.section();
                lines.push(Line::styled(
                    format!("      [{table}] {key}  {}", r.formula),
                    t.style(Role::Chrome),
                ));
            }
        }
        if i == app.selected {
            selected_rows.1 = rows_of(&lines);
        }
    }
    let visible = usize::from(area.height.saturating_sub(2));
    let scroll = selected_rows.1.saturating_sub(visible).min(selected_rows.0);
    let title = if app.busy {
        " revisions (re-synthesizing…) "
    } else {
        " revisions (space accepts, enter shows formulas) "
    };
    let title = if scroll > 0 && !app.busy {
        " revisions (↑ more above; space accepts) "
    } else {
        title
    };
    frame.render_widget(
        Paragraph::new(lines)
            .wrap(Wrap { trim: false })
            .scroll((u16::try_from(scroll).unwrap_or(u16::MAX), 0))
            .block(Block::default().borders(Borders::ALL).title(title))
            .style(app.theme.style(Role::Chrome)),
        area,
    );
}

fn trace_panel(app: &App) -> Panel<'_> {
    let t = &app.theme;
    let mut lines: Vec<Line<'_>> = Vec::new();
    let trace = app.analysis.as_ref().and_then(|a| a.trace.as_ref());
    if trace.is_none()
        && let Some(run) = app.analysis.as_ref().and_then(|a| a.run.as_ref())
    {
        return controller_panel(app, run);
    }
    match trace {
        None => {
            let note = match &app.analysis {
                Some(a) if a.pending => format!(
                    "computing an execution ({}; c cancels)…",
                    app.stage.as_deref().unwrap_or("the environment's fixpoint")
                ),
                Some(a) => a.note.clone().unwrap_or_else(|| NO_EXECUTION.into()),
                None => NO_EXECUTION.into(),
            };
            lines.push(Line::styled(note, t.style(Role::Chrome)));
        }
        Some(tr) => {
            let step = app.step.min(tr.steps.len().saturating_sub(1));
            if let Some(s) = tr.steps.get(step) {
                lines.push(Line::styled(
                    format!("step {} of {}", step, tr.steps.len().saturating_sub(1)),
                    t.style(Role::Title),
                ));
                lines.push(Line::from(format!(
                    "cell {}  regions {}  moved by {}",
                    s.cell,
                    words::regions_label(&s.regions),
                    s.command.clone().unwrap_or_else(|| "-".into())
                )));
                lines.push(Line::from(format!(
                    "inputs {}  env sets next {}",
                    words::inputs_label(&s.inputs),
                    words::inputs_label(&s.next_inputs)
                )));
                lines.push(Line::from(words::keeps_from(&s.blocking)));
            }
            let ending = match &tr.ending {
                Ending::Deadlock { broken } if step + 1 == tr.steps.len() => {
                    let moves = words::broken_moves(broken);
                    let mut text = format!("deadlock here: {}", words::deadlock_sentence(tr));
                    if let Some(first) = moves.first() {
                        let others = match moves.len() - 1 {
                            0 => String::new(),
                            1 => "; and 1 other command".into(),
                            n => format!("; and {n} other commands"),
                        };
                        text.push_str(&format!(" ({first}{others})"));
                    }
                    text
                }
                Ending::Deadlock { .. } => "ends in a deadlock (f jumps there)".into(),
                Ending::Livelock {
                    cycle_start,
                    blocked_goal,
                } => format!(
                    "livelock: {} (f jumps there)",
                    words::livelock_sentence(*cycle_start, blocked_goal)
                ),
            };
            lines.push(Line::styled(ending, t.style(Role::Bad)));
        }
    }
    Panel {
        lines,
        title: " execution (← → steps) ",
    }
}

/// A realizable task: the current step of the controller's execution.
fn controller_panel<'a>(app: &'a App, run: &'a ControllerRun) -> Panel<'a> {
    let t = &app.theme;
    let mut lines: Vec<Line<'_>> = Vec::new();
    let step = app.step.min(run.steps.len().saturating_sub(1));
    if let Some(s) = run.steps.get(step) {
        lines.push(Line::styled(
            format!("step {} of {}", step, run.steps.len().saturating_sub(1)),
            t.style(Role::Title),
        ));
        lines.extend(position_lines(s));
        if let Some(fulfilled) = &s.reached {
            lines.push(Line::styled(fulfilled.sentence(), t.style(Role::Good)));
        }
    }
    lines.push(Line::styled(run.ending.clone(), t.style(Role::Good)));
    lines.push(Line::from(format!(
        "{}; p: you set them",
        crate::tui::analysis::controller::POLICY
    )));
    Panel {
        lines,
        title: " controller's execution (← → steps) ",
    }
}

/// Where a controller step has the robot: its cell, regions and command, the inputs, the
/// goal it heads for.
fn position_lines(s: &ControllerStep) -> [Line<'static>; 3] {
    let regions = words::regions_label(&s.regions);
    let place = match &s.outputs {
        Some(outputs) => format!("outputs {outputs}"),
        None => format!(
            "cell {}  regions {regions}  moved by {}",
            s.cell,
            s.command.as_deref().unwrap_or("-")
        ),
    };
    [
        Line::from(place),
        Line::from(format!("inputs {}", inputs_label(&s.inputs))),
        Line::from(format!(
            "the controller heads for GF {} (goal {})",
            s.pursuing,
            s.rank + 1
        )),
    ]
}

/// Playing the environment: where the robot is, the inputs to set, what the robot answered.
fn drive_panel(app: &App) -> Panel<'_> {
    let t = &app.theme;
    let mut lines: Vec<Line<'_>> = Vec::new();
    if let (Some(drive), Some(controller)) = (
        &app.drive,
        app.analysis.as_ref().and_then(|a| a.controller.as_ref()),
    ) && let Some(at) = drive.path.last()
    {
        lines.push(Line::styled(
            format!(
                "you are the environment, move {}",
                drive.path.len() - drive.given
            ),
            t.style(Role::Title),
        ));
        lines.extend(position_lines(at));
        let label = |i: usize| inputs_label(&controller.inputs_of(&drive.legal[i]));
        if drive.legal.is_empty() {
            lines.push(Line::styled("no legal inputs", t.style(Role::Bad)));
        } else {
            let choice = drive.choice.min(drive.legal.len() - 1);
            lines.push(Line::from(format!(
                "set {} of {}: {}; enter sets them",
                choice + 1,
                drive.legal.len(),
                label(choice)
            )));
            let all: Vec<String> = (0..drive.legal.len())
                .map(|i| format!("{} {}", i + 1, label(i)))
                .collect();
            lines.push(Line::from(format!("legal: {}", all.join(", "))));
        }
        if let Some(said) = &drive.said {
            lines.push(Line::styled(said.clone(), t.style(Role::Good)));
        }
    }
    Panel {
        lines,
        title: " environment (← → choose, enter sets, esc) ",
    }
}

/// Selection mode: what lives in the selected cell.
fn cell_panel(app: &App) -> Panel<'_> {
    let t = &app.theme;
    let mut lines: Vec<Line<'_>> = Vec::new();
    if let (Some((row, col)), Some(a)) = (app.cursor, &app.analysis)
        && let Some(ws) = &a.workspace
    {
        let k = u32::try_from(row * ws.cols + col).unwrap_or(u32::MAX);
        let name = format!("x{}", k + 1);
        let regions: Vec<&str> = ws
            .regions
            .iter()
            .filter(|r| r.cells.binary_search(&k).is_ok())
            .map(|r| r.name.as_str())
            .collect();
        let what = if ws.obstacles.binary_search(&k).is_ok() {
            "an obstacle".to_string()
        } else if regions.is_empty() {
            "free, in no region".to_string()
        } else {
            format!("in {}", regions.join(", "))
        };
        lines.push(Line::styled(
            format!("cell {name} (row {row}, column {col}): {what}"),
            t.style(Role::Title),
        ));
        let status = match a.marks.get(&k) {
            Some(crate::tui::analysis::Mark::Deadlock) => {
                "a deadlock cell: the environment can leave the robot no safe move here"
            }
            Some(crate::tui::analysis::Mark::Committed) => {
                "deadlock-committed: from here the environment can force a deadlock"
            }
            Some(crate::tui::analysis::Mark::Cut) => {
                "a cut cell: the environment holds the robot back here"
            }
            None => "not highlighted",
        };
        lines.push(Line::from(status));
        if let Some(counter) = &a.counter {
            lines.push(Line::from(square_facts(&counter.square_facts(k))));
        }
        let visits: Vec<String> = a
            .placed
            .iter()
            .enumerate()
            .filter(|(_, p)| p.square == Some(k))
            .map(|(i, _)| i.to_string())
            .collect();
        if !visits.is_empty() {
            lines.push(Line::from(format!(
                "the execution is here at step {}",
                visits.join(", ")
            )));
        }
        let mentions: Vec<String> = app
            .entries()
            .iter()
            .filter(|e| e.proposal.cells.contains(&name))
            .map(|e| e.proposal.explanation.clone())
            .collect();
        if mentions.is_empty() {
            lines.push(Line::from("no revision mentions it"));
        }
        for m in mentions {
            lines.push(Line::from(format!("revision: {m}")));
        }
    }
    Panel {
        lines,
        title: " cell (arrows move, esc leaves) ",
    }
}

/// "2,304 abstraction cells; 12 counterstrategy states (5 explored: 1 deadlock, 0 cut)".
fn square_facts(f: &crate::tui::analysis::SquareFacts) -> String {
    let mut said = match f.abstract_cells {
        Some(n) => format!("{n} abstraction cells; "),
        None => String::new(),
    };
    said.push_str(&format!("{} counterstrategy states (", f.states));
    if f.expanded < f.states {
        said.push_str(&format!("{} explored: ", f.expanded));
    }
    // The paper's cut states are the map's cut cells (its N^c test); the states' own coarser
    // `cut` flag (against the whole losing region) would contradict them, so it is not shown.
    said.push_str(&format!("{} deadlock)", f.deadlocks));
    said
}

/// Play mode: where the robot is, what the environment just set, and the commands to pick.
fn play_panel(app: &App) -> Panel<'_> {
    let t = &app.theme;
    let mut lines: Vec<Line<'_>> = Vec::new();
    if let (Some(play), Some(counter)) = (
        &app.play,
        app.analysis.as_ref().and_then(|a| a.counter.clone()),
    ) && let Some(&at) = play.path.last()
    {
        let loaded = &counter.loaded;
        let explorer = counter
            .explorer
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner);
        let cs = explorer.strategy();
        let state = &cs.states[at];
        let game = &loaded.game;
        let inputs = |values: &[u32]| -> String {
            cs.input_vars
                .iter()
                .zip(values)
                .map(|(&v, &x)| {
                    let name = &game.variables[v].name;
                    if x == 1 {
                        name.clone()
                    } else {
                        format!("!{name}")
                    }
                })
                .collect::<Vec<_>>()
                .join(" ")
        };
        let cell = loaded.task.as_ref().map_or_else(
            || {
                let outputs: Vec<u32> = cs.command_vars.iter().map(|&v| state.values[v]).collect();
                let set = crate::tui::app::command_label(loaded, &cs.command_vars, &outputs);
                format!("outputs {set}")
            },
            |(_, l)| l.cell_name(state.values[l.cell]),
        );
        let current: Vec<u32> = cs.input_vars.iter().map(|&v| state.values[v]).collect();
        lines.push(Line::styled(
            format!(
                "you are the robot, move {} at {cell}; inputs {}",
                play.path.len() - 1,
                inputs(&current)
            ),
            t.style(Role::Title),
        ));
        lines.push(Line::from(format!(
            "the environment sets {} next",
            inputs(&state.input)
        )));
        let name = |m: &crate::strategy::counter::CounterMove| {
            crate::tui::app::command_label(loaded, &cs.command_vars, &m.command)
        };
        match state.moves.get(play.choice) {
            None => lines.push(Line::styled("no possible system moves", t.style(Role::Bad))),
            Some(m) => {
                let verdict = if m.breaks_safety {
                    "breaks a guarantee"
                } else {
                    "safe"
                };
                lines.push(Line::from(format!(
                    "command {} of {}: {} ({verdict}); enter takes it",
                    play.choice + 1,
                    state.moves.len(),
                    name(m)
                )));
                let safe: Vec<String> = state
                    .moves
                    .iter()
                    .enumerate()
                    .filter(|(_, m)| !m.breaks_safety)
                    .map(|(i, m)| format!("{} {}", i + 1, name(m)))
                    .collect();
                lines.push(Line::from(if safe.is_empty() {
                    "every command breaks a guarantee".to_string()
                } else {
                    format!("safe: {}", safe.join(", "))
                }));
            }
        }
        if let Some(said) = &play.said {
            lines.push(Line::styled(said.clone(), t.style(Role::Bad)));
        }
    }
    Panel {
        lines,
        title: " play (← → command, enter/1-9 take, o other outcome, esc) ",
    }
}

/// The lower panel's content: wrapped lines under a title.
struct Panel<'a> {
    lines: Vec<Line<'a>>,
    title: &'static str,
}

impl Panel<'_> {
    /// Rows it takes at `width` columns with its border.
    fn rows(&self, width: u16) -> u16 {
        let wrapped = super::wrapped_rows(&self.lines, width.saturating_sub(2));
        u16::try_from(wrapped).unwrap_or(u16::MAX).saturating_add(2)
    }

    /// A bordered panel of wrapped lines in the chrome style.
    fn draw(self, frame: &mut Frame<'_>, app: &App, area: Rect) {
        frame.render_widget(
            Paragraph::new(self.lines)
                .wrap(Wrap { trim: false })
                .block(Block::default().borders(Borders::ALL).title(self.title))
                .style(app.theme.style(Role::Chrome)),
            area,
        );
    }
}
