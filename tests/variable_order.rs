//! The static variable order of slugs files (`src/game/order.rs`) on the shape of spec LTLMoP
//! writes: regions on a ring, one Boolean output per region, a "region completed" input
//! `r_rc` per region, and "exactly one" constraints over all of them. The relation stays
//! small only when each `r_rc` sits near its `r` and its ring neighbours; an order that
//! gathers the inputs in one block and the outputs in another grows it exponentially in the
//! number of regions (the public `fmr_challenge` spec of jadecastro/LTLMoP: 338,281 nodes).

mod external;

use specmend::game::SymbolicGame;
use std::path::Path;

/// `ring(n)` as LTLMoP compiles it to `.slugsin`: the robot actuates a region next to the
/// completed one; completion follows the actuated region; both are one-hot in the next state.
fn ring(n: usize) -> String {
    let region = |i: usize| format!("r{}", i % n);
    let done = |i: usize| format!("r{}_rc", i % n);
    let any = |names: Vec<String>| format!("{}{}", "| ".repeat(names.len() - 1), names.join(" "));
    let exactly_one = |name: &dyn Fn(usize) -> String, out: &mut Vec<String>| {
        for i in 0..n {
            let others: Vec<String> = (0..n)
                .filter(|&k| k != i)
                .map(|k| format!("{}'", name(k)))
                .collect();
            out.push(format!("| ! {}' ! {}", name(i), any(others)));
        }
        out.push(any((0..n).map(|k| format!("{}'", name(k))).collect()));
    };
    let mut lines = vec!["[INPUT]".to_string()];
    lines.extend((0..n).map(done));
    lines.push("[OUTPUT]".into());
    lines.extend((0..n).map(region));
    lines.push("[ENV_TRANS]".into());
    for i in 0..n {
        let (d, r, d1, r1) = (done(i), region(i), done(i + 1), region(i + 1));
        lines.push(format!("| ! & {d} {r} {d}'"));
        lines.push(format!("| ! & {d} {r1} | {d}' {d1}'"));
        lines.push(format!("| ! & {d1} {r} | {d1}' {d}'"));
    }
    exactly_one(&done, &mut lines);
    lines.push("[SYS_TRANS]".into());
    for i in 0..n {
        let (before, after) = (region(i + n - 1), region(i + 1));
        lines.push(format!(
            "| ! {}' | | {}' {before}' {after}'",
            done(i),
            region(i)
        ));
    }
    exactly_one(&region, &mut lines);
    let start = |name: &dyn Fn(usize) -> String| {
        let rest: Vec<String> = (1..n).map(|k| format!("! {}", name(k))).collect();
        format!("{}{} {}", "& ".repeat(n - 1), name(0), rest.join(" "))
    };
    lines.push("[ENV_INIT]".into());
    lines.push(start(&done));
    lines.push("[SYS_INIT]".into());
    lines.push(start(&region));
    lines.push("[ENV_LIVENESS]".into());
    let progress: Vec<String> = (0..n)
        .map(|i| format!("& {} {}'", region(i), done(i)))
        .chain((0..n).map(|i| format!("& {} ! {}'", region(i), region(i))))
        .collect();
    lines.push(any(progress));
    lines.push("[SYS_LIVENESS]".into());
    lines.push(done(n / 2));
    lines.join("\n") + "\n"
}

fn relation_nodes(n: usize) -> usize {
    let loaded = specmend::load::load(&ring(n), Path::new("ring.slugsin")).unwrap();
    SymbolicGame::new(&loaded.game, 1 << 24)
        .unwrap()
        .relation_nodes
}

#[test]
fn ltlmop_region_rings_keep_a_small_relation() {
    // Measured: 534 nodes at 12 regions with the weighted FORCE order, 7,584 with the
    // unweighted one (which grows about 3x per two regions). The bound allows a linear or
    // quadratic growth in the number of regions, not the exponential one.
    for n in [8, 12, 16] {
        let nodes = relation_nodes(n);
        assert!(nodes <= 8 * n * n, "{n} regions: {nodes} relation nodes");
    }
}

#[test]
fn the_ring_is_a_realizable_spec() {
    // The generator is meant to write a spec that is realizable (the robot follows the
    // completions around the ring): a broken generator would make the size test vacuous.
    // slugs, run by hand on `ring(6)`, `ring(8)` and `ring(12)`, says realizable too.
    let loaded = specmend::load::load(&ring(6), Path::new("ring.slugsin")).unwrap();
    let report = specmend::check::check_game(&loaded.game, 1 << 24).unwrap();
    assert!(report.realizable);
}

fn corpus_relation_nodes(file: &str) -> usize {
    let path = external::path("slugs").join("generated").join(file);
    let text = std::fs::read_to_string(&path).unwrap();
    let loaded = specmend::load::load(&text, &path).unwrap();
    SymbolicGame::new(&loaded.game, 1 << 26)
        .unwrap()
        .relation_nodes
}

#[test]
fn each_corpus_family_gets_the_order_that_suits_it() {
    if external::absent("slugs") {
        return;
    }
    // One hyperedge per conjunct finds the moving obstacle's two axes (3,471 nodes with one
    // per formula, 699 split); one per formula keeps cinderella's inputs beside the buckets
    // they fill (1,482 nodes; 48,254 split). The game keeps the smallest candidate.
    let obstacle = corpus_relation_nodes("moving_obstacle_16x16_4glitches.structuredslugs");
    assert!(
        obstacle <= 1_500,
        "moving obstacle: {obstacle} relation nodes"
    );
    let cinderella = corpus_relation_nodes("cinderella_stepmother_n6c1_15_by_5.structuredslugs");
    assert!(
        cinderella <= 3_000,
        "cinderella: {cinderella} relation nodes"
    );
    // The factory files keep unweighted FORCE: 8,315 nodes, 11,041 weighted.
    let factory = corpus_relation_nodes("factory_assembly_5x3_1_0errors.structuredslugs");
    assert!(factory <= 9_500, "factory: {factory} relation nodes");
}
