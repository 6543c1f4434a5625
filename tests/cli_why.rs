//! `specmend why` and what `check` and `revise` say about a task that fails: the JSON
//! contract of the README, the blame on both sides, a task without a start, and `revise
//! --weaken`, on the project's own spec and small slugs files written here (each one's
//! answer derived by hand in its comment).

mod common;
mod external;

use common::specmend;
use serde_json::Value;
use std::path::PathBuf;

fn json(out: &std::process::Output) -> serde_json::Value {
    serde_json::from_slice(&out.stdout)
        .unwrap_or_else(|e| panic!("{e}: {}", String::from_utf8_lossy(&out.stdout)))
}

/// A file of its own in a fresh directory.
fn temp_file(name: &str, text: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("specmend-why-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join(name);
    std::fs::write(&file, text).unwrap();
    file
}

/// `text` with its 1-based line `n` emptied (the other lines keep their numbers).
fn without_line(text: &str, n: usize) -> String {
    without_lines(text, &[n])
}

/// `text` with its 1-based lines `lines` emptied.
fn without_lines(text: &str, lines: &[usize]) -> String {
    text.split('\n')
        .enumerate()
        .map(|(i, l)| if lines.contains(&(i + 1)) { "" } else { l })
        .collect::<Vec<_>>()
        .join("\n")
}

/// What `check` says of `text` written as a file called `name` (with `extra` arguments), in
/// the words of `dropping_from_file`.
fn check_label(name: &str, text: &str, extra: &[&str]) -> &'static str {
    let file = temp_file(&format!("edited-{name}"), text);
    let mut args = vec!["check", "--json"];
    args.extend_from_slice(extra);
    args.push(file.to_str().unwrap());
    let v = json(&specmend(&args));
    match (v["realizable"].as_bool(), v["vacuous"].as_bool()) {
        (Some(true), Some(false)) => "realizable",
        (Some(true), Some(true)) => "vacuous",
        (Some(false), _) => "unrealizable",
        _ => panic!("check --json: {v}"),
    }
}

/// The 1-based lines of a slugs file's written guarantees (the formula lines of its
/// `SYS_*` sections).
fn guarantee_lines(text: &str) -> Vec<usize> {
    let mut section = "";
    let mut lines = Vec::new();
    for (i, line) in text.lines().enumerate() {
        let line = line.trim();
        if line.starts_with('[') {
            section = line;
        } else if !line.is_empty() && !line.starts_with('#') && section.starts_with("[SYS_") {
            lines.push(i + 1);
        }
    }
    lines
}

/// The lines of a core in the JSON, by line number.
fn core_lines(v: &Value, key: &str) -> Vec<Value> {
    v[key].as_array().cloned().unwrap_or_default()
}

/// The line numbers of a list of line references (`another_conflict`).
fn numbers(list: &Value) -> Vec<u64> {
    list.as_array()
        .map(|a| a.iter().filter_map(|r| r["line"].as_u64()).collect())
        .unwrap_or_default()
}

/// Every `dropping_from_file` of `v`'s core lines (all kinds) against `check` of the file
/// with that line deleted; every `another_conflict` against `check` of the file with every
/// other guarantee deleted. Returns how many lines were confirmed.
fn confirm_deletions(name: &str, text: &str, v: &Value, extra: &[&str]) -> usize {
    let mut lines = core_lines(v, "core");
    lines.extend(core_lines(v, "together_core"));
    lines.extend(core_lines(v, "breakable_assumptions"));
    lines.extend(core_lines(&v["false_assumptions"], "lines"));
    for line in &lines {
        let n = line["line"].as_u64().unwrap() as usize;
        assert_eq!(
            line["dropping_from_file"],
            check_label(name, &without_line(text, n), extra),
            "{name}: deleting line {n}: {line}"
        );
        let another = numbers(&line["another_conflict"]);
        if !another.is_empty() && v["verdict"] == "unrealizable" {
            assert!(!another.contains(&(n as u64)), "{name}: {line}");
            let others: Vec<usize> = guarantee_lines(text)
                .into_iter()
                .filter(|l| !another.contains(&(*l as u64)))
                .collect();
            assert_eq!(
                check_label(name, &without_lines(text, &others), extra),
                "unrealizable",
                "{name}: the other conflict of line {n} ({another:?}) does not conflict"
            );
        }
    }
    lines.len()
}

/// A file of slugs' corpus, or of its sample when the full corpus is absent (`None`, said on
/// stderr, when neither holds it).
fn corpus_file(path: &str) -> Option<PathBuf> {
    external::file("slugs", path)
}

/// A waiter that must deliver infinitely often but promises never to deliver: no help
/// from the environment can change that (the robot is to blame), and dropping either line
/// fixes it.
const NEVER_DELIVERS: &str =
    "[INPUT]\norder\n\n[OUTPUT]\ndeliver\n\n[SYS_TRANS]\n! deliver'\n\n[SYS_LIVENESS]\ndeliver\n";

/// A waiter that may deliver only when nothing was ordered, and must deliver infinitely
/// often: an environment that orders forever wins, one that stops ordering lets it win (the
/// environment is to blame).
const ORDERS_FOREVER: &str = "[INPUT]\norder\n\n[OUTPUT]\ndeliver\n\n[SYS_TRANS]\n| ! order' ! deliver'\n\n[SYS_LIVENESS]\ndeliver\n";

#[test]
fn the_json_contract_on_the_paper_example() {
    let out = specmend(&["why", "--json", "specs/paper_example1.toml"]);
    assert_eq!(out.status.code(), Some(1));
    let v = json(&out);
    assert_eq!(v["realizable"], false);
    assert_eq!(v["blame"], "environment");
    // Example 1's sensor guarantee alone conflicts with the goals: dropping it fixes the task.
    let text = std::fs::read_to_string("specs/paper_example1.toml").unwrap();
    let line = text
        .lines()
        .position(|l| l.contains("sen' -> !r2'"))
        .expect("the guarantee is in the file")
        + 1;
    let core = v["core"].as_array().unwrap();
    assert_eq!(core.len(), 1, "{v}");
    assert_eq!(core[0]["section"], "sys.safety");
    assert_eq!(core[0]["index"], 0);
    assert_eq!(core[0]["line"], line);
    assert_eq!(core[0]["formula"], "sen' -> !r2'");
    assert_eq!(core[0]["dropping"], "realizable");
}

#[test]
fn the_robot_is_blamed_with_the_slugs_lines_at_fault() {
    let file = temp_file("never.slugsin", NEVER_DELIVERS);
    let out = specmend(&["why", "--json", file.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(1));
    let v = json(&out);
    assert_eq!(v["blame"], "robot");
    let lines: Vec<(String, u64, String)> = v["core"]
        .as_array()
        .unwrap()
        .iter()
        .map(|l| {
            (
                l["section"].as_str().unwrap().to_string(),
                l["line"].as_u64().unwrap(),
                l["dropping"].as_str().unwrap().to_string(),
            )
        })
        .collect();
    assert_eq!(
        lines,
        [
            ("SYS_TRANS".to_string(), 8, "realizable".to_string()),
            ("SYS_LIVENESS".to_string(), 11, "realizable".to_string())
        ]
    );
    let out = specmend(&["why", file.to_str().unwrap()]);
    let said = String::from_utf8_lossy(&out.stdout);
    assert!(said.contains("Even if the environment helps"), "{said}");
}

#[test]
fn the_environment_is_blamed_when_its_help_would_do() {
    let file = temp_file("orders.slugsin", ORDERS_FOREVER);
    let out = specmend(&["why", "--json", file.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(1));
    assert_eq!(json(&out)["blame"], "environment");
}

#[test]
fn check_points_to_why_and_revise_prints_the_diagnosis() {
    let file = temp_file("never2.slugsin", NEVER_DELIVERS);
    let out = specmend(&["check", file.to_str().unwrap()]);
    let said = String::from_utf8_lossy(&out.stdout);
    assert!(said.contains("specmend why"), "{said}");
    let out = specmend(&["revise", "--yes", file.to_str().unwrap()]);
    let said = String::from_utf8_lossy(&out.stdout);
    assert_eq!(out.status.code(), Some(1), "{said}");
    assert!(said.contains("the robot is to blame"), "{said}");
    assert!(said.contains("line    8"), "{said}");
    assert!(said.contains("--weaken"), "{said}");
    assert_eq!(std::fs::read_to_string(&file).unwrap(), NEVER_DELIVERS);
}

#[test]
fn revise_weakens_a_guarantee_only_when_asked() {
    let file = temp_file("never3.slugsin", NEVER_DELIVERS);
    let out_file = file.with_file_name("weakened.slugsin");
    let out = specmend(&[
        "revise",
        "--yes",
        "--weaken",
        file.to_str().unwrap(),
        "-o",
        out_file.to_str().unwrap(),
    ]);
    let said = String::from_utf8_lossy(&out.stdout);
    assert_eq!(out.status.code(), Some(0), "{said}");
    assert!(said.contains("changes what the robot promises"), "{said}");
    let weakened = std::fs::read_to_string(&out_file).unwrap();
    let dropped: Vec<&str> = NEVER_DELIVERS
        .lines()
        .zip(weakened.lines())
        .filter(|(a, b)| a != b)
        .map(|(a, _)| a)
        .collect();
    assert_eq!(dropped.len(), 1, "{weakened}");
    assert!(
        ["! deliver'", "deliver"].contains(&dropped[0]),
        "{dropped:?}"
    );
    let out = specmend(&["check", out_file.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(0));
}

#[test]
fn contradictory_env_init_is_reported_as_check_calls_it_with_its_lines() {
    // slugs calls a file without initial inputs realizable; `why` says there is no start,
    // with the vacuity flag `check` computes (there is no start to make vacuous), and names
    // the two lines that contradict each other (not the third).
    let text = "[INPUT]\na\nb\n\n[OUTPUT]\nc\n\n[ENV_INIT]\na\n! a\nb\n\n[SYS_LIVENESS]\nc\n";
    let file = temp_file("contradiction.slugsin", text);
    let out = specmend(&["why", "--json", file.to_str().unwrap()]);
    let v = json(&out);
    let check = json(&specmend(&["check", "--json", file.to_str().unwrap()]));
    assert_eq!(v["verdict"], "no_initial_position", "{v}");
    assert_eq!(v["realizable"], check["realizable"]);
    assert_eq!(v["vacuous"], check["vacuous"]);
    let lines: Vec<u64> = v["core"]
        .as_array()
        .unwrap()
        .iter()
        .map(|l| l["line"].as_u64().unwrap())
        .collect();
    assert_eq!(lines, [9, 10]);
    // Deleting either line leaves a start; `check` then solves the file.
    for line in v["core"].as_array().unwrap() {
        let n = line["line"].as_u64().unwrap() as usize;
        let edited = without_line(text, n);
        assert_eq!(
            line["dropping_from_file"],
            check_label("contradiction.slugsin", &edited, &[]),
            "line {n}"
        );
    }
}

#[test]
fn a_realizable_task_says_so() {
    let out = specmend(&["why", "--json", "specs/patrol_grid.toml"]);
    assert_eq!(out.status.code(), Some(0));
    let v = json(&out);
    assert_eq!(v["realizable"], true);
    assert_eq!(v["verdict"], "realizable");
    assert!(v["core"].as_array().unwrap().is_empty());
}

#[test]
fn the_analyses_show_where_safety_and_liveness_meet() {
    let file = temp_file("never4.slugsin", NEVER_DELIVERS);
    let out = specmend(&["why", "--json", "--analyze", file.to_str().unwrap()]);
    let v = json(&out);
    let rows = v["analyses"]["interaction"].as_array().unwrap();
    assert_eq!(rows.len(), 16);
    // `! deliver'` and `GF deliver` conflict together, and only together.
    for row in rows {
        let both = row["sys_safety"] == true && row["sys_liveness"] == true;
        assert_eq!(row["realizable"], !both, "{row}");
    }
    let said = v["analyses"]["sentences"][0].as_str().unwrap();
    assert!(
        said.contains("the robot's safety guarantees and the robot's liveness guarantees"),
        "{said}"
    );
}

#[test]
fn the_analyses_name_the_assumptions_a_realizable_task_does_not_need() {
    // The waiter wins if orders stop infinitely often (needed); the assumption `1` (true)
    // is not needed.
    let text = format!("{ORDERS_FOREVER}\n[ENV_LIVENESS]\n! order\n1\n");
    let file = temp_file("fair.slugsin", &text);
    let out = specmend(&["why", "--json", "--analyze", file.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(0));
    let v = json(&out);
    let unneeded: Vec<&str> = v["analyses"]["unneeded_assumptions"]
        .as_array()
        .unwrap()
        .iter()
        .map(|l| l["formula"].as_str().unwrap())
        .collect();
    assert_eq!(unneeded, ["1"]);
}

#[test]
fn fastslow_is_vacuous_for_why_as_for_check_and_every_label_is_true_of_the_file() {
    let Some(file) = corpus_file("examples/fastslow/fastslow_ICRA.slugsin") else {
        return;
    };
    let path = file.to_str().unwrap();
    let v = json(&specmend(&["why", "--json", path]));
    let check = json(&specmend(&["check", "--json", path]));
    assert_eq!(check["vacuous"], true, "{check}");
    assert_eq!(v["vacuous"], check["vacuous"]);
    assert_eq!(v["realizable"], true);
    assert_eq!(v["verdict"], "vacuous");
    let text = std::fs::read_to_string(&file).unwrap();
    let confirmed = confirm_deletions("fastslow_ICRA.slugsin", &text, &v, &[]);
    assert!(confirmed >= 2, "{v}");
    // The old output called every line of this core "drop → realizable"; deleting some of
    // them leaves the file vacuous or unrealizable, and the labels say so.
    let labels: Vec<&Value> = v["core"]
        .as_array()
        .unwrap()
        .iter()
        .map(|l| &l["dropping_from_file"])
        .collect();
    assert!(labels.iter().any(|l| *l != "realizable"), "{labels:?}");
    // Each line's deletion is said once, in the words of its label.
    let said = v["deletions"].as_array().unwrap();
    for line in v["core"].as_array().unwrap() {
        let n = line["line"].as_u64().unwrap().to_string();
        let about: Vec<&str> = said
            .iter()
            .filter_map(Value::as_str)
            .filter(|s| {
                let deleted = s.split(" alone").next().unwrap_or("");
                s.starts_with("Deleting") && deleted.split([' ', ',']).any(|w| w == n)
            })
            .collect();
        assert_eq!(about.len(), 1, "line {n}: {about:?}");
        let words = match line["dropping_from_file"].as_str().unwrap() {
            "realizable" => "fixes the task",
            "vacuous" => "only vacuously",
            _ => "unrealizable",
        };
        assert!(about[0].contains(words), "line {n}: {}", about[0]);
    }
}

#[test]
fn baby_network_line_88_does_not_fix_the_file_and_the_other_conflict_is_named() {
    let Some(file) = corpus_file("examples/baby_network.slugsin") else {
        return;
    };
    let path = file.to_str().unwrap();
    let v = json(&specmend(&["why", "--json", path]));
    let text = std::fs::read_to_string(&file).unwrap();
    assert_eq!(text.lines().nth(87).map(str::trim), Some("port_START"));
    let line = v["core"]
        .as_array()
        .unwrap()
        .iter()
        .find(|l| l["line"] == 88)
        .cloned()
        .unwrap_or_else(|| panic!("line 88 in the core: {v}"));
    // The old output said "drop → realizable" here: true of the core, not of the file.
    assert_eq!(line["dropping"], "realizable");
    assert_eq!(line["dropping_from_file"], "unrealizable", "{line}");
    assert_eq!(
        check_label("baby_network.slugsin", &without_line(&text, 88), &[]),
        "unrealizable"
    );
    let another = numbers(&line["another_conflict"]);
    assert!(!another.is_empty() && !another.contains(&88), "{line}");
    confirm_deletions("baby_network.slugsin", &text, &v, &[]);
    // The text says it, naming the other conflict's lines.
    let out = specmend(&["why", path]);
    let said = String::from_utf8_lossy(&out.stdout);
    let sentence = said
        .lines()
        .map(str::trim)
        .find(|l| {
            let deleted = l.split(" alone").next().unwrap_or("");
            l.starts_with("Deleting") && deleted.split([' ', ',']).any(|w| w == "88")
        })
        .unwrap_or_else(|| panic!("a sentence on line 88: {said}"));
    assert!(sentence.contains("another conflict remains"), "{sentence}");
    for n in &another {
        assert!(sentence.contains(&n.to_string()), "{n} in {sentence}");
    }
    // The lines whose deletion fixes the file are listed first.
    let core = v["core"].as_array().unwrap();
    let first_bad = core
        .iter()
        .position(|l| l["dropping_from_file"] != "realizable")
        .unwrap_or(core.len());
    assert!(
        core[first_bad..]
            .iter()
            .all(|l| l["dropping_from_file"] != "realizable"),
        "{v}"
    );
}

#[test]
fn section_3_2_names_the_false_assumption_then_the_conflict_then_what_keeps_the_assumptions() {
    let Some(file) = corpus_file(
        "examples/specification_debugging_examples/section_3_2_errorneous_spec.structuredslugs",
    ) else {
        return;
    };
    let path = file.to_str().unwrap();
    let v = json(&specmend(&["why", "--json", path]));
    assert_eq!(v["blame"], "robot");
    // By hand: `rough'` always (18) and `GF ! rough'` (21) cannot both hold; without `! r`
    // (10) the robot picks `r` to equal `p` at the start, without `(r' <-> (r <-> ! p))` (17)
    // it sets `r'` false, and either way the environment, bound by `q | q'` (13), must
    // break `!q | r` (14) a step later: those two only keep the assumptions.
    let roles: Vec<(u64, String)> = v["core"]
        .as_array()
        .unwrap()
        .iter()
        .map(|l| {
            (
                l["line"].as_u64().unwrap(),
                l["role"].as_str().unwrap().to_string(),
            )
        })
        .collect();
    let role = |n: u64| roles.iter().find(|(l, _)| *l == n).map(|(_, r)| r.as_str());
    assert_eq!(role(18), Some("conflict"), "{roles:?}");
    assert_eq!(role(21), Some("conflict"), "{roles:?}");
    assert_eq!(role(10), Some("keeps_assumptions"), "{roles:?}");
    assert_eq!(role(17), Some("keeps_assumptions"), "{roles:?}");
    let breakable: Vec<u64> = core_lines(&v, "breakable_assumptions")
        .iter()
        .map(|l| l["line"].as_u64().unwrap())
        .collect();
    assert!(breakable.contains(&14), "{breakable:?}");
    // From the starts with q, `! r` makes `!q | r` false at once: an assumption problem,
    // named before anything else.
    let false_lines: Vec<u64> = core_lines(&v["false_assumptions"], "lines")
        .iter()
        .map(|l| l["line"].as_u64().unwrap())
        .collect();
    assert_eq!(false_lines, [14], "{v}");
    let sentences: Vec<&str> = v["sentences"]
        .as_array()
        .unwrap()
        .iter()
        .filter_map(Value::as_str)
        .collect();
    assert!(sentences[0].contains("(line 14)"), "{sentences:?}");
    // Then the conflict, naming 18 and 21 and neither 10 nor 17, before any sentence that
    // names 10 or 17.
    let conflict = sentences
        .iter()
        .position(|s| s.starts_with("The conflict"))
        .unwrap_or_else(|| panic!("{sentences:?}"));
    let named = |s: &str, n: u64| s.contains(&format!("(line {n})"));
    assert!(named(sentences[conflict], 18) && named(sentences[conflict], 21));
    assert!(!named(sentences[conflict], 10) && !named(sentences[conflict], 17));
    let first_keeping = sentences
        .iter()
        .position(|s| named(s, 10) || named(s, 17))
        .unwrap_or(usize::MAX);
    assert!(conflict < first_keeping, "{sentences:?}");
    assert!(
        sentences[first_keeping].contains("only because without them the robot could make"),
        "{}",
        sentences[first_keeping]
    );
    let text = std::fs::read_to_string(&file).unwrap();
    confirm_deletions("section_3_2.structuredslugs", &text, &v, &[]);
}

/// `ENV_TRANS` is `0`: the environment never has a legal move; `SYS_INIT` `a` constrains
/// an input, so slugs' rule fails on the input `! a` whatever the game.
const FALSE_ENV_TRANS: &str =
    "[INPUT]\na\n\n[OUTPUT]\nb\n\n[ENV_TRANS]\n0\n\n[SYS_INIT]\na\n\n[SYS_LIVENESS]\nb\n";

#[test]
fn a_false_env_trans_is_named_first() {
    let file = temp_file("false_env_trans.slugsin", FALSE_ENV_TRANS);
    let v = json(&specmend(&["why", "--json", file.to_str().unwrap()]));
    assert_eq!(v["verdict"], "unrealizable", "{v}");
    let false_lines: Vec<(u64, &str)> = v["false_assumptions"]["lines"]
        .as_array()
        .unwrap_or_else(|| panic!("false assumptions in {v}"))
        .iter()
        .map(|l| (l["line"].as_u64().unwrap(), l["section"].as_str().unwrap()))
        .collect();
    assert_eq!(false_lines, [(8, "ENV_TRANS")]);
    let first = v["sentences"][0].as_str().unwrap();
    assert!(first.contains("`0` (line 8)"), "{first}");
    // Before this change the file was blamed on `a` (line 11) alone, with "these guarantees
    // conflict even when the environment helps".
    let said: Vec<&str> = v["sentences"]
        .as_array()
        .unwrap()
        .iter()
        .filter_map(Value::as_str)
        .collect();
    assert!(
        !said.iter().any(|s| s.contains("conflict even when")),
        "{said:?}"
    );
    let constraint = said
        .iter()
        .find(|s| s.contains("`a` (line 11) constrains the inputs"))
        .unwrap_or_else(|| panic!("{said:?}"));
    assert!(constraint.contains("--sys-init robotics"), "{constraint}");
    let constrained: Vec<u64> = core_lines(&v["input_constraints"], "lines")
        .iter()
        .map(|l| l["line"].as_u64().unwrap())
        .collect();
    assert_eq!(constrained, [11]);
    confirm_deletions("false_env_trans.slugsin", FALSE_ENV_TRANS, &v, &[]);
}

/// `SYS_INIT` `a` constrains the input `a`; the robot may set `b` only when `a` comes next,
/// the environment promises `a` infinitely often, the robot must show `b` infinitely often.
const SYS_INIT_ON_INPUT: &str = "[INPUT]\na\n\n[OUTPUT]\nb\n\n[SYS_INIT]\na\n\n[SYS_TRANS]\n| ! b' a'\n\n[ENV_LIVENESS]\na\n\n[SYS_LIVENESS]\nb\n";

/// The same robot promising never to show `b`: unrealizable by either rule.
const NEVER_B: &str = "[INPUT]\na\n\n[OUTPUT]\nb\n\n[SYS_INIT]\na\n\n[SYS_TRANS]\n! b'\n\n[ENV_LIVENESS]\na\n\n[SYS_LIVENESS]\nb\n";

#[test]
fn a_sys_init_on_inputs_is_said_so_and_sys_init_robotics_reads_it_as_ltlmop_does() {
    let file = temp_file("init_on_input.slugsin", SYS_INIT_ON_INPUT);
    let path = file.to_str().unwrap();
    let v = json(&specmend(&["why", "--json", path]));
    assert_eq!(v["verdict"], "unrealizable", "{v}");
    assert_eq!(v["sys_init"], "slugs");
    assert_eq!(v["input_constraints"]["inputs_without_start"], 1, "{v}");
    let said: Vec<&str> = v["sentences"]
        .as_array()
        .unwrap()
        .iter()
        .filter_map(Value::as_str)
        .collect();
    assert!(
        said.iter()
            .any(|s| s.contains("(line 8) constrains the inputs")
                && s.contains("--sys-init robotics")),
        "{said:?}"
    );
    assert!(
        !said.iter().any(|s| s.contains("conflict even when")),
        "{said:?}"
    );
    let robotics = json(&specmend(&[
        "why",
        "--json",
        "--sys-init",
        "robotics",
        path,
    ]));
    assert_eq!(robotics["verdict"], "realizable", "{robotics}");
    assert_eq!(robotics["sys_init"], "robotics");
    // The verdicts of both rules against an explicit evaluation of slugs' definitions, which
    // tell the rules apart on the first file (by hand: with `b' = a'` the robot wins from
    // every position, but the input `! a` has no start SYS_INIT allows).
    assert_eq!(brute_force(Safety::BOnlyWithA), (false, true));
    for (name, text, safety) in [
        ("init_on_input", SYS_INIT_ON_INPUT, Safety::BOnlyWithA),
        ("never_b", NEVER_B, Safety::NeverB),
    ] {
        let file = temp_file(&format!("{name}.slugsin"), text);
        let path = file.to_str().unwrap();
        let explicit = brute_force(safety);
        for (rule, expected) in [("slugs", explicit.0), ("robotics", explicit.1)] {
            let out = specmend(&["check", "--sys-init", rule, path]);
            assert_eq!(
                out.status.code(),
                Some(i32::from(!expected)),
                "{name} under {rule}: {}",
                String::from_utf8_lossy(&out.stdout)
            );
        }
    }
    // A TOML task's sys.init always says where the robot starts.
    let out = specmend(&["check", "--sys-init", "slugs", "specs/paper_example1.toml"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        String::from_utf8_lossy(&out.stderr).contains("--sys-init slugs applies to slugs files")
    );
}

/// The robot's safety in the two files of the test above.
#[derive(Clone, Copy)]
enum Safety {
    /// `b' -> a'`.
    BOnlyWithA,
    /// `! b'`.
    NeverB,
}

/// slugs' definitions evaluated explicitly for the game over one input `a` and one output
/// `b` with `SYS_INIT a`, `GF a` assumed, `GF b` required and the given safety: the
/// position `(a, b)` is a pair of bits; `Win = νZ. μY. νX. CPre((b ∧ Z') ∨ Y' ∨ (¬a ∧ X'))`
/// (the liveness formulas are unprimed, so they read the position moved from) with
/// `CPre(T)(v) = ∀a'. ∃b'. safe(a', b') ∧ T(v, (a', b'))`. Returns (slugs' default rule:
/// every input has an initial output with `a` that wins; the robotics rule: every position
/// with `a` wins).
fn brute_force(safety: Safety) -> (bool, bool) {
    let positions: Vec<(bool, bool)> =
        vec![(false, false), (false, true), (true, false), (true, true)];
    let index = |(a, b): (bool, bool)| usize::from(a) * 2 + usize::from(b);
    let safe = |a2: bool, b2: bool| match safety {
        Safety::BOnlyWithA => !b2 || a2,
        Safety::NeverB => !b2,
    };
    let cpre = |target: &dyn Fn((bool, bool), (bool, bool)) -> bool| -> Vec<bool> {
        positions
            .iter()
            .map(|&v| {
                [false, true].iter().all(|&a2| {
                    [false, true]
                        .iter()
                        .any(|&b2| safe(a2, b2) && target(v, (a2, b2)))
                })
            })
            .collect()
    };
    let mut z = vec![true; 4];
    loop {
        let mut y = vec![false; 4];
        loop {
            let mut x = vec![true; 4];
            loop {
                let new_x = cpre(&|v, next| {
                    (v.1 && z[index(next)]) || y[index(next)] || (!v.0 && x[index(next)])
                });
                if new_x == x {
                    break;
                }
                x = new_x;
            }
            let new_y: Vec<bool> = y.iter().zip(&x).map(|(a, b)| *a || *b).collect();
            if new_y == y {
                break;
            }
            y = new_y;
        }
        if y == z {
            break;
        }
        z = y;
    }
    let win = |a: bool, b: bool| z[index((a, b))];
    // SYS_INIT `a`: for the input `! a` no output is allowed.
    let slugs = [false, true]
        .iter()
        .all(|&a| [false, true].iter().any(|&b| a && win(a, b)));
    let robotics = [false, true].iter().all(|&b| win(true, b));
    (slugs, robotics)
}

#[test]
fn why_and_check_agree_on_realizable_and_vacuous_for_every_spec_and_example() {
    let mut files: Vec<PathBuf> = std::fs::read_dir("specs")
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    if let Some(dir) = corpus_file("examples") {
        let table = std::fs::read_to_string(dir.join("../verdicts.tsv")).unwrap();
        for row in table.lines().skip(1) {
            let cols: Vec<&str> = row.split('\t').collect();
            let fast = cols
                .get(2)
                .and_then(|s| s.parse::<f64>().ok())
                .is_some_and(|s| s < 10.0);
            if cols[0].starts_with("examples/") && fast {
                files.push(dir.join("..").join(cols[0]));
            }
        }
    }
    files.sort();
    for file in &files {
        let path = file.to_str().unwrap();
        let why = json(&specmend(&["why", "--json", path]));
        let check = json(&specmend(&["check", "--json", path]));
        assert_eq!(why["realizable"], check["realizable"], "{path}");
        assert_eq!(why["vacuous"], check["vacuous"], "{path}");
        assert!(
            why["verdict"] == check["verdict"] || why["verdict"] == "no_initial_position",
            "{path}: why {} check {}",
            why["verdict"],
            check["verdict"]
        );
    }
}
