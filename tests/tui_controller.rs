//! The terminal UI on realizable tasks: the synthesized controller's execution in the
//! execution panel and on the map, and the play as the environment (the user sets the
//! inputs, the controller answers). Every command shown is checked against the game read
//! independently of the UI: the move is in the abstraction and breaks no safety formula.

use specmend::ir::logic::Game;
use specmend::session::{Limits, Session};
use specmend::simulate::eval::eval_formula;
use specmend::tui::analysis::ControllerStep;
use specmend::tui::app::{App, Key};
use std::path::PathBuf;

mod tui_common;
use tui_common::{frame, text};

/// Example tasks open in the dark theme; a key's re-synthesis runs at once.
fn opened(name: &str) -> App {
    tui_common::opened(name, "dark")
}

fn opened_with(source: String, path: PathBuf) -> App {
    tui_common::opened_with(source, path, "dark")
}

fn press(app: &mut App, key: Key) {
    tui_common::press_settled(app, key);
}

/// The paper's Example 1 with its two revisions accepted by keyboard (the deadlock one, then
/// the livelock one): realizable.
fn example_revised() -> App {
    let mut app = opened("paper_example1.toml");
    for _ in 0..2 {
        let open = app.entries().iter().position(|e| e.open()).unwrap();
        while app.selected < open {
            press(&mut app, Key::Down);
        }
        press(&mut app, Key::Char(' '));
    }
    assert!(app.analysis.as_ref().unwrap().report.realizable);
    app
}

/// The task of `app` with its accepted revisions, read and solved by the library itself
/// (not through the UI): the game the controller's moves are checked against.
fn game_of(app: &App) -> Game {
    let mut session = Session::open(
        app.source.to_string(),
        app.path.clone(),
        Limits::default(),
        &mut |_, _| {},
    )
    .unwrap();
    session.set_accepted(app.accepted.clone());
    let solved = session.solve().unwrap();
    assert!(solved.report.realizable);
    solved.loaded.game.clone()
}

/// The move `from → to` is one the game allows: the inputs keep every `[env] safety`
/// formula, the command is available in the robot's cell and may lead to the cell it
/// landed in, and the step keeps every `[sys] safety` formula (the revisions included).
fn assert_allowed(game: &Game, from: &ControllerStep, to: &ControllerStep) {
    let (a, b) = (&from.values, &to.values);
    let at = format!("{} → {} by {:?}", from.cell, to.cell, to.command);
    for f in &game.env_safety {
        assert!(eval_formula(f, a, Some(b)), "env safety broken at {at}");
    }
    for f in &game.sys_safety {
        assert!(eval_formula(f, a, Some(b)), "sys safety broken at {at}");
    }
    let m = game.motion.as_ref().unwrap();
    let cells = m
        .moves
        .successors(a[m.cell], b[m.command])
        .unwrap_or_else(|| panic!("command not available at {at}"));
    assert!(cells.contains(&b[m.cell]), "the abstraction forbids {at}");
}

/// Where the robot glyph is in the frame's map panel.
fn robot_at(app: &App) -> (u16, u16) {
    let buffer = frame(app, 100, 30);
    let hits: Vec<(u16, u16)> = (1..buffer.area.height)
        .flat_map(|y| (1..29).map(move |x| (x, y)))
        .filter(|&(x, y)| buffer[(x, y)].symbol() == "@")
        // The legend's own `@`.
        .filter(|&(x, y)| buffer[(x + 2, y)].symbol() != "r")
        .collect();
    assert_eq!(hits.len(), 1, "{}", text(&buffer));
    hits[0]
}

#[test]
fn a_realizable_task_shows_its_controller_instead_of_no_execution() {
    let mut app = example_revised();
    let shown = text(&frame(&app, 100, 30));
    assert!(!shown.contains("no execution to show"), "{shown}");
    assert!(
        shown.contains(" controller's execution (← → steps) "),
        "{shown}"
    );
    assert!(shown.contains("step 0 of 20"), "{shown}");
    assert!(shown.contains("the controller heads for GF r2"), "{shown}");
    assert!(
        shown.contains("every goal fulfilled once by step"),
        "{shown}"
    );
    press(&mut app, Key::Right);
    press(&mut app, Key::Right);
    let shown = text(&frame(&app, 100, 30));
    let step = &app.analysis.as_ref().unwrap().run.as_ref().unwrap().steps[2];
    let line = format!(
        "cell {}  regions {}  moved by {}",
        step.cell,
        step.regions.join(","),
        step.command.as_deref().unwrap()
    );
    assert!(shown.contains("step 2 of 20"), "{shown}");
    assert!(shown.contains(&line), "{line}\n{shown}");
    insta::assert_snapshot!(shown);
    // At 80×24 too, nothing of the panel is cut off.
    let small = text(&frame(&app, 80, 24));
    assert!(small.contains("set them"), "{small}");
}

#[test]
fn the_arrows_walk_the_robot_along_the_controllers_path() {
    let mut app = example_revised();
    let steps = app
        .analysis
        .as_ref()
        .unwrap()
        .run
        .as_ref()
        .unwrap()
        .steps
        .clone();
    assert!(steps.len() > 20);
    let cols = 4;
    let origin = robot_at(&app);
    let square = |k: usize| steps[k].placed.square.unwrap() as u16;
    let expected = |k: usize| {
        let (row, col) = (square(k) / cols, square(k) % cols);
        let (row0, col0) = (square(0) / cols, square(0) % cols);
        // Two characters a cell.
        (origin.0 + 2 * col - 2 * col0, origin.1 + row - row0)
    };
    let mut moved = false;
    for k in 1..steps.len() {
        press(&mut app, Key::Right);
        assert_eq!(app.step, k);
        assert_eq!(robot_at(&app), expected(k), "step {k}");
        moved |= square(k) != square(0);
    }
    assert!(moved, "the robot moves");
    press(&mut app, Key::Right);
    assert_eq!(app.step, steps.len() - 1, "the last step is the last");
    press(&mut app, Key::Home);
    assert_eq!(robot_at(&app), origin);
    press(&mut app, Key::Char('G'));
    assert_eq!(app.step, steps.len() - 1);
    press(&mut app, Key::Char('g'));
    assert_eq!(app.step, 0);
    press(&mut app, Key::End);
    assert_eq!(robot_at(&app), expected(steps.len() - 1));
}

/// Every grid spec, debugged to realizable (accepting proposals in turn), and a continuous
/// one realizable as written: each step of the controller's execution is a move the game
/// allows, the environment changes its inputs whenever `ρe` lets it (the documented policy),
/// and the controller fulfils every goal.
#[test]
fn every_step_of_the_execution_is_a_move_the_game_allows() {
    for name in [
        "paper_example1.toml",
        "door_grid.toml",
        "factory_grid.toml",
        "patrol_grid.toml",
        "door_unicycle.toml",
    ] {
        let mut app = opened(name);
        let mut rounds = 0;
        while !app.analysis.as_ref().unwrap().report.realizable {
            rounds += 1;
            assert!(rounds <= 4, "{name}");
            let open = app.entries().iter().position(|e| e.open()).unwrap();
            while app.selected < open {
                press(&mut app, Key::Down);
            }
            press(&mut app, Key::Char(' '));
        }
        let game = game_of(&app);
        let a = app.analysis.as_ref().unwrap();
        let run = a
            .run
            .as_ref()
            .unwrap_or_else(|| panic!("{name}: {:?}", a.note));
        let controller = a.controller.as_ref().unwrap();
        assert!(run.steps.len() > 20, "{name}");
        assert!(
            run.ending.starts_with("every goal fulfilled"),
            "{name}: {}",
            run.ending
        );
        assert_eq!(run.steps[0].command, None, "{name}: the start");
        for pair in run.steps.windows(2) {
            let (from, to) = (&pair[0], &pair[1]);
            assert_allowed(&game, from, to);
            assert!(to.command.is_some(), "{name}");
            let legal = controller.legal_inputs(from).unwrap();
            let changes = legal.iter().any(|p| controller.inputs_of(p) != from.inputs);
            if changes {
                assert_ne!(
                    to.inputs, from.inputs,
                    "{name}: the environment changes its inputs"
                );
            }
        }
    }
}

#[test]
fn playing_the_environment_the_robot_answers_the_inputs_chosen() {
    let mut app = example_revised();
    let game = game_of(&app);
    // The play starts at the execution's current step: the first where the environment may
    // set sen (the deadlock revision forbids it within 2.2 m of r2).
    let a = app.analysis.as_ref().unwrap();
    let (run, controller) = (a.run.clone().unwrap(), a.controller.clone().unwrap());
    let start = (0..run.steps.len())
        .find(|&k| controller.legal_inputs(&run.steps[k]).unwrap().len() == 2)
        .unwrap();
    for _ in 0..start {
        press(&mut app, Key::Right);
    }
    press(&mut app, Key::Char('p'));
    assert!(app.drive.is_some() && app.play.is_none());
    assert_eq!(app.drive.as_ref().unwrap().path, run.steps[..=start]);
    let shown = text(&frame(&app, 100, 30));
    assert!(
        shown.contains(" environment (← → choose, enter sets, esc) "),
        "{shown}"
    );
    assert!(shown.contains("you are the environment, move 0"), "{shown}");
    // The second choice in value order is sen on.
    assert!(shown.contains("legal: 1 !sen, 2 sen"), "{shown}");
    let before = robot_at(&app);
    press(&mut app, Key::Right);
    assert!(text(&frame(&app, 100, 30)).contains("set 2 of 2: sen"));
    press(&mut app, Key::Enter);
    let drive = app.drive.as_ref().unwrap();
    assert_eq!(drive.path.len(), start + 2);
    let (from, to) = (&drive.path[start], &drive.path[start + 1]);
    assert_eq!(
        to.inputs,
        vec![("sen".to_string(), true)],
        "the input chosen"
    );
    assert_allowed(&game, from, to);
    let command = to.command.clone().unwrap();
    let shown = text(&frame(&app, 100, 30));
    let said = format!("you set sen: the robot takes {command} to {}", to.cell);
    assert!(shown.contains(&said), "{said}\n{shown}");
    assert!(shown.contains("inputs sen"), "{shown}");
    assert_ne!(robot_at(&app), before, "the robot moved");
    insta::assert_snapshot!(shown);
    // `1`–`9` set a choice directly: `1` is sen off.
    press(&mut app, Key::Char('1'));
    let drive = app.drive.as_ref().unwrap();
    let (from, to) = (&drive.path[start + 1], &drive.path[start + 2]);
    assert_eq!(to.inputs, vec![("sen".to_string(), false)]);
    assert_allowed(&game, from, to);
    // Walk on: whatever the user sets, the robot keeps to the game.
    for k in 0..12 {
        press(&mut app, Key::Char(if k % 3 == 0 { '2' } else { '1' }));
    }
    let drive = app.drive.as_ref().unwrap();
    assert!(drive.path.len() > 10);
    for pair in drive.path.windows(2) {
        assert_allowed(&game, &pair[0], &pair[1]);
    }
    // esc leaves: the controller's own execution is back, at the step the play began.
    press(&mut app, Key::Esc);
    assert!(app.drive.is_none());
    assert_eq!(app.step, start);
    assert_eq!(robot_at(&app), before);
    let a = app.analysis.as_ref().unwrap();
    let run = a.run.as_ref().unwrap();
    let placed: Vec<_> = run.steps.iter().map(|s| s.placed.clone()).collect();
    assert_eq!(a.placed, placed);
    assert!(text(&frame(&app, 100, 30)).contains(" controller's execution (← → steps) "));
}

/// A continuous model: the abstraction may take the robot to several cells after a
/// command, and `o` lands it in another one, still one the command may lead to.
#[test]
fn o_lands_the_robot_in_another_cell_of_the_command() {
    let mut app = opened("door_unicycle.toml");
    assert!(app.analysis.as_ref().unwrap().report.realizable);
    let game = game_of(&app);
    press(&mut app, Key::Char('p'));
    let mut tried = 0;
    while app.drive.as_ref().unwrap().path.last().unwrap().outcomes < 2 {
        tried += 1;
        assert!(tried < 30, "no command with two outcomes");
        press(&mut app, Key::Enter);
    }
    let drive = app.drive.as_ref().unwrap();
    let n = drive.path.len();
    let first = drive.path[n - 1].clone();
    press(&mut app, Key::Char('o'));
    let drive = app.drive.as_ref().unwrap();
    assert_eq!(drive.path.len(), n);
    let other = &drive.path[n - 1];
    assert_ne!(other.values, first.values);
    assert_eq!(other.command, first.command, "the same command");
    assert_eq!(other.inputs, first.inputs, "the same inputs");
    assert_allowed(&game, &drive.path[n - 2], other);
    let said = drive.said.as_deref().unwrap();
    assert!(said.contains("o for another"), "{said}");
    let shown = text(&frame(&app, 110, 36)).replace("│\n│", " ");
    assert!(shown.contains("abstraction allows"), "{shown}");
}

/// A slugs file has no map: the steps name the system's outputs, and the play answers with
/// the outputs the controller sets (`c' = ¬a'` here).
#[test]
fn a_slugs_file_shows_the_outputs_the_controller_sets() {
    let source = "[INPUT]\na\nb\n\n[OUTPUT]\nc\n\n[ENV_INIT]\n| ! a ! b\n\n[SYS_INIT]\nc\n\n\
                  [ENV_TRANS]\n| a' b'\n\n[SYS_TRANS]\n^ c' a'\n";
    let mut app = opened_with(source.to_string(), PathBuf::from("safety.slugsin"));
    assert!(app.analysis.as_ref().unwrap().report.realizable);
    let run = app.analysis.as_ref().unwrap().run.clone().unwrap();
    for step in &run.steps[1..] {
        let a = step.inputs.iter().find(|(n, _)| n == "a").unwrap().1;
        let c = if a { "c=0" } else { "c=1" };
        assert_eq!(step.outputs.as_deref(), Some(c), "{step:?}");
    }
    let shown = text(&frame(&app, 100, 30));
    assert!(shown.contains("outputs c="), "{shown}");
    press(&mut app, Key::Char('p'));
    let shown = text(&frame(&app, 100, 30));
    assert!(shown.contains("legal: 1 !a b, 2 a !b, 3 a b"), "{shown}");
    press(&mut app, Key::Char('3'));
    let drive = app.drive.as_ref().unwrap();
    let last = drive.path.last().unwrap();
    assert_eq!(last.inputs, vec![("a".into(), true), ("b".into(), true)]);
    assert_eq!(last.outputs.as_deref(), Some("c=0"));
    let said = drive.said.as_deref().unwrap();
    assert!(
        said.starts_with("you set a b: the controller sets c=0"),
        "{said}"
    );
}

/// A goal of one position (a region) is credited at the step where the robot is in it while
/// the controller heads for it — not one step later, on the move out (the controller pane
/// once said "fulfilled" at step 13 for a goal reached at step 12). Each credit is checked
/// by evaluating the goal's formula at that step, independently of the controller.
#[test]
fn a_goal_is_credited_at_the_step_that_reaches_it() {
    let mut checked = 0;
    for app in [example_revised(), opened("patrol_grid.toml")] {
        let game = game_of(&app);
        let run = app.analysis.as_ref().unwrap().run.clone().unwrap();
        let holds = |goal: usize, s: &ControllerStep| {
            eval_formula(&game.sys_liveness[goal], &s.values, None)
        };
        for (k, s) in run.steps.iter().enumerate() {
            let pursued_here = holds(s.rank, s);
            match &s.reached {
                Some(f) => {
                    assert!(!f.by_move, "step {k}: these goals name no next position");
                    assert_eq!(f.goal, s.rank, "step {k}: the goal pursued here");
                    assert!(
                        holds(f.goal, s),
                        "step {k}: credited where it does not hold"
                    );
                    checked += 1;
                }
                None => assert!(!pursued_here, "step {k}: the goal holds here, uncredited"),
            }
            // The rank moves on right after the step that fulfils it (one goal: it stays).
            if let Some(next) = run.steps.get(k + 1)
                && game.sys_liveness.len() > 1
            {
                assert_eq!(
                    next.rank != s.rank,
                    pursued_here,
                    "step {k}: the controller goes on to the next goal after fulfilling one"
                );
            }
        }
    }
    assert!(checked >= 3, "only {checked} goals credited");
}
