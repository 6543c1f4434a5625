//! The continuous abstraction (the paper's Definition 2) checked against the dynamics it
//! abstracts, by sampling:
//! - soundness: a trajectory from any point of a cell, under a command available there, ends
//!   in a cell the abstraction lists as a successor (and stays in the workspace);
//! - the BDD `δa` holds exactly the successor lists of the move table;
//! - the ε-strengthened region cells keep their margin at every point of the cell;
//! - a cancelled abstraction stops with an error.

use specmend::abstraction::continuous::{self, StateGrid};
use specmend::abstraction::dynamics::{integrate, model_named};
use specmend::check;
use specmend::game::SymbolicGame;
use specmend::ir::logic::{Motion, MoveTable};
use specmend::ir::lower::{self, Geometry};
use specmend::spec::{Robot, Task};
use specmend::strategy::valuations;
use std::path::Path;
use std::sync::Arc;

/// A small deterministic generator (splitmix64), so failures reproduce.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }
    /// Uniform in `[0, 1)`.
    fn unit(&mut self) -> f64 {
        (self.next() >> 11) as f64 / (1u64 << 53) as f64
    }
}

fn load(spec: &str) -> (Task, lower::Layout, specmend::ir::logic::Game) {
    let path = format!("{}/specs/{spec}", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap();
    let loaded = check::load(&text, Path::new(&path)).unwrap();
    let (task, layout) = loaded.task.unwrap();
    (task, layout, loaded.game)
}

fn parts(layout: &lower::Layout, game: &specmend::ir::logic::Game) -> (Arc<StateGrid>, Motion) {
    let Geometry::Continuous(grid) = &layout.geometry else {
        panic!("not a continuous task")
    };
    (grid.clone(), game.motion.clone().unwrap())
}

/// Trajectories from random points of random cells land in listed successors.
fn check_soundness(spec: &str, samples: usize) {
    let (task, layout, game) = load(spec);
    let (grid, motion) = parts(&layout, &game);
    let Robot::Continuous(robot) = &task.robot else {
        panic!()
    };
    let model = model_named(&robot.model).unwrap();
    let mut rng = Rng(7);
    let mut checked = 0;
    while checked < samples {
        let cell = motion.free_cells[rng.below(motion.free_cells.len())];
        let command = rng.below(grid.inputs.len()) as u32;
        let Some(successors) = motion.moves.successors(cell, command) else {
            continue;
        };
        let centre = grid.centre(cell);
        let start: Vec<f64> = centre
            .iter()
            .zip(&grid.axes)
            // Anywhere in the half-open cell, its lower edge included.
            .map(|(c, a)| c + (rng.unit() - 0.5) * a.width * 0.999_999)
            .collect();
        let end = integrate::flow(
            model.as_ref(),
            &start,
            &grid.inputs[command as usize],
            grid.tau,
            integrate::STEP,
        );
        let landed = grid.cell_of(&end);
        assert!(
            landed.is_some_and(|l| successors.contains(&l)),
            "{spec}: from {start:?} in {} under {} the robot reaches {end:?} ({:?}), not one of {} successors",
            grid.label(cell),
            grid.command_label(command),
            landed.map(|l| grid.label(l)),
            successors.len()
        );
        checked += 1;
    }
}

#[test]
fn unicycle_trajectories_end_in_predicted_cells() {
    check_soundness("factory_unicycle.toml", 3000);
}

#[test]
fn double_integrator_trajectories_end_in_predicted_cells() {
    check_soundness("door_double_integrator.toml", 3000);
}

/// The BDD holds the same successors as the explicit lists, for random (cell, command).
#[test]
fn the_bdd_relation_equals_the_move_table() {
    let (_task, layout, game) = load("door_double_integrator.toml");
    let (_grid, motion) = parts(&layout, &game);
    let MoveTable::Factored(f) = &motion.moves else {
        panic!()
    };
    let g = SymbolicGame::new(&game, check::DEFAULT_NODE_BUDGET).unwrap();
    let delta = &g.motion.as_ref().unwrap().delta;
    let mut rng = Rng(11);
    let mut compared = 0;
    for _ in 0..400 {
        let cell = motion.free_cells[rng.below(motion.free_cells.len())];
        let command = rng.below(f.commands as usize) as u32;
        let mut current = vec![0u32; game.variables.len()];
        current[motion.cell] = cell;
        let here = valuations::restrict_current(&g.enc, delta, &current);
        let fix: Vec<_> = g.enc.vars[motion.command]
            .next
            .iter()
            .enumerate()
            .map(|(b, &v)| (v, (command >> b) & 1 == 1))
            .collect();
        let successors_bdd = here.restrict(&fix);
        let y_next = &g.enc.vars[motion.cell].next;
        let mut from_bdd: Vec<u32> = valuations::assignments(&successors_bdd, y_next, usize::MAX)
            .iter()
            .map(|r| valuations::decode(r))
            .collect();
        from_bdd.sort_unstable();
        let listed = motion.moves.successors(cell, command).unwrap_or_default();
        assert_eq!(from_bdd, listed, "cell {cell} command {command}");
        compared += usize::from(!listed.is_empty());
    }
    assert!(
        compared > 50,
        "only {compared} available (cell, command) pairs sampled"
    );
}

/// Every point of a deflated cell is `ε` inside its region; every point of a cell outside the
/// inflated set is `ε` away from it.
#[test]
fn region_cells_keep_their_margin_over_the_whole_cell() {
    let (task, layout, _game) = load("factory_unicycle.toml");
    let Geometry::Continuous(grid) = &layout.geometry else {
        panic!()
    };
    let Robot::Continuous(robot) = &task.robot else {
        panic!()
    };
    let ws = &task.workspace;
    let eps = robot.epsilon;
    let mut rng = Rng(3);
    for region in &ws.regions {
        let cells = continuous::region_cells(ws, grid, &region.cells, eps);
        assert!(
            !cells.deflated.is_empty(),
            "{}: no deflated cell",
            region.name
        );
        for _ in 0..500 {
            let deflated = cells.deflated[rng.below(cells.deflated.len())];
            let c = grid.centre(deflated);
            let (x, y) = (
                c[0] + (rng.unit() - 0.5) * grid.axes[0].width,
                c[1] + (rng.unit() - 0.5) * grid.axes[1].width,
            );
            // The square of radius ε around the point lies in the region: test its corners
            // and centre against the map squares.
            for (dx, dy) in [
                (0.0, 0.0),
                (-1.0, -1.0),
                (-1.0, 1.0),
                (1.0, -1.0),
                (1.0, 1.0),
            ] {
                let p = (x + dx * eps * 0.999, y + dy * eps * 0.999);
                let square = StateGrid::map_square(ws, p.0, p.1);
                assert!(
                    square.is_some_and(|k| region.cells.contains(&k)),
                    "{}: point {p:?} of deflated cell {} is outside",
                    region.name,
                    grid.label(deflated)
                );
            }
            let any = motion_free_cell(&mut rng, grid);
            if cells.inflated.binary_search(&any).is_err() {
                let c = grid.centre(any);
                let d = continuous::distance_to_squares(ws, &region.cells, c[0], c[1]);
                let half_diagonal = grid.axes[0].width.hypot(grid.axes[1].width) / 2.0;
                assert!(
                    d > eps,
                    "{}: {} is within ε but not inflated",
                    region.name,
                    grid.label(any)
                );
                assert!(d + half_diagonal > eps);
            }
        }
    }
}

fn motion_free_cell(rng: &mut Rng, grid: &StateGrid) -> u32 {
    let indices: Vec<u32> = grid
        .axes
        .iter()
        .map(|a| rng.below(a.count as usize) as u32)
        .collect();
    grid.code(&indices)
}

#[test]
fn a_cancelled_abstraction_stops_with_an_error() {
    let path = format!("{}/specs/factory_unicycle.toml", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap();
    let (task, _) = specmend::spec::parse(&text, Path::new(&path)).unwrap();
    let mut calls = 0;
    let result = lower::compile_with_progress(&task, &mut |done, _| {
        calls += 1;
        done < 3
    });
    assert!(
        matches!(
            result,
            Err(lower::CompileError::Abstraction(
                continuous::AbstractionError::Cancelled
            ))
        ),
        "{:?}",
        result.err()
    );
    assert_eq!(
        calls, 4,
        "progress is reported once per command until cancelled"
    );
}
