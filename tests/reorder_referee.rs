//! Reordering between fixpoint passes (`specmend::game::reorder`) against the independent
//! explicit-state referee of `tests/referee/`: random grid tasks, exported to `.slugsin`
//! and read back (a game without a robot, whose order may be sifted), solved with a sift
//! and a rebuild after every pass. A `Z` carried into the new order wrongly (a bit renamed
//! to another, a level read as a variable) changes verdicts or counts here.

mod referee;

use std::path::Path;

use referee::generator::random_task;
use referee::solver::solve;
use specmend::game::SymbolicGame;
use specmend::game::reorder::ReorderPolicy;
use specmend::slugs::export::slugsin;

const TASKS: u64 = 300;

#[test]
fn reordering_every_pass_agrees_with_the_referee() {
    let mut mismatches = Vec::new();
    let (mut compared, mut reordered) = (0, 0);
    for seed in 0..TASKS {
        let task = random_task(seed);
        let expected = solve(&task);
        // Without an initial position slugs' rule (the export's) calls a game realizable
        // and the task file's rule does not; those games say nothing about the order.
        if expected.initial == 0 {
            continue;
        }
        let text = task.to_toml();
        let loaded = specmend::load::load(&text, Path::new("generated.toml")).unwrap();
        let exported = slugsin(&loaded.game).unwrap();
        let back = specmend::load::load(&exported.text, Path::new("generated.slugsin")).unwrap();
        let game = SymbolicGame::new(&back.game, 2_000_000).unwrap();
        let (in_order, solution, _) = game
            .solve_for_verdict(&back.game, &ReorderPolicy::every_pass())
            .unwrap();
        reordered += usize::from(in_order.is_some());
        let solved_in = in_order.as_ref().unwrap_or(&game);
        let got = solved_in.initial_verdict(&solution.win).unwrap();
        compared += 1;
        let got = (
            got.realizable,
            got.initial_positions as usize,
            got.winning_initial as usize,
        );
        let want = (
            expected.realizable,
            expected.initial,
            expected.winning_initial,
        );
        if got != want {
            mismatches.push(format!(
                "seed {seed}: reordered engine (realizable, initial, winning) = {got:?}, referee \
                 {want:?}\n{text}"
            ));
        }
    }
    println!("{compared} tasks, {reordered} solved in a sifted order");
    assert!(
        mismatches.is_empty(),
        "{} mismatches:\n{}",
        mismatches.len(),
        mismatches[..mismatches.len().min(4)].join("\n")
    );
    // Many games change order at some pass: the carry is exercised, not skipped.
    assert!(
        reordered * 3 >= compared,
        "only {reordered} of {compared} reordered"
    );
}
