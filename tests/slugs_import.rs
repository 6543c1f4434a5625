//! The slugs importers against slugs itself: every corpus file parses, our compilation of each
//! generated `.structuredslugs` agrees with slugs' own compiled `.slugsin` on random valuations,
//! targeted semantics and errors, and no input makes the parser panic.

mod external;

use specmend::ir::logic::{F, Formula, Game, Owner};
use specmend::slugs::{self, Dialect, SlugsError};
use std::collections::HashMap;
use std::path::{Path, PathBuf};

fn corpus(relative: &str) -> PathBuf {
    external::path("slugs").join(relative)
}

fn parse_file(path: &Path) -> Result<Game, SlugsError> {
    let source =
        std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let dialect = Dialect::from_path(path).expect("a slugs extension");
    slugs::parse(&source, path, dialect)
}

fn structured(source: &str) -> Result<Game, SlugsError> {
    slugs::parse(source, Path::new("t.structuredslugs"), Dialect::Structured)
}

fn slugsin(source: &str) -> Result<Game, SlugsError> {
    slugs::parse(source, Path::new("t.slugsin"), Dialect::Slugsin)
}

/// xorshift64, fixed seed: reproducible valuations without a dependency.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        let mut x = self.0;
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        self.0 = x;
        x
    }
    fn bit(&mut self) -> bool {
        self.next() >> 33 & 1 == 1
    }
}

/// `[current, next]` value of each (Boolean) variable.
type Valuation = Vec<[bool; 2]>;

/// Evaluates a formula DAG iteratively, memoized by node address (valid for one valuation).
fn eval(root: &F, valuation: &Valuation, memo: &mut HashMap<*const Formula, bool>) -> bool {
    let key = |f: &Formula| f as *const Formula;
    let mut stack: Vec<(&Formula, bool)> = vec![(&**root, false)];
    while let Some((node, expanded)) = stack.pop() {
        if memo.contains_key(&key(node)) {
            continue;
        }
        let children: Vec<&Formula> = match node {
            Formula::Const(_) | Formula::In { .. } => vec![],
            Formula::Not(a) => vec![&**a],
            Formula::And(a, b) | Formula::Or(a, b) | Formula::Xor(a, b) | Formula::Iff(a, b) => {
                vec![&**a, &**b]
            }
        };
        if !expanded && !children.is_empty() {
            stack.push((node, true));
            stack.extend(children.into_iter().map(|c| (c, false)));
            continue;
        }
        let get = |f: &F| memo[&key(f)];
        let value = match node {
            Formula::Const(v) => *v,
            Formula::In {
                var,
                primed,
                values,
            } => values.contains(&u32::from(valuation[*var][usize::from(*primed)])),
            Formula::Not(a) => !get(a),
            Formula::And(a, b) => get(a) && get(b),
            Formula::Or(a, b) => get(a) || get(b),
            Formula::Xor(a, b) => get(a) != get(b),
            Formula::Iff(a, b) => get(a) == get(b),
        };
        memo.insert(key(node), value);
    }
    memo[&key(root)]
}

fn sections(game: &Game) -> [(&'static str, &Vec<F>); 6] {
    [
        ("env_init", &game.env_init),
        ("sys_init", &game.sys_init),
        ("env_safety", &game.env_safety),
        ("sys_safety", &game.sys_safety),
        ("env_liveness", &game.env_liveness),
        ("sys_liveness", &game.sys_liveness),
    ]
}

/// Evaluates `f` where the named variables have the given `[current, next]` values and all
/// others are false.
fn holds(game: &Game, f: &F, set: &[(&str, [bool; 2])]) -> bool {
    let mut valuation = vec![[false; 2]; game.variables.len()];
    for (name, value) in set {
        let id = game
            .variables
            .iter()
            .position(|v| v.name == *name)
            .unwrap_or_else(|| panic!("{name}"));
        valuation[id] = *value;
    }
    eval(f, &valuation, &mut HashMap::new())
}

/// The bit variables of integer `x`, least significant first.
fn int_bits(game: &Game, x: &str) -> Vec<usize> {
    let prefix = format!("{x}@");
    (0..game.variables.len())
        .filter(|&i| game.variables[i].name.starts_with(&prefix))
        .collect()
}

/// A valuation with integer `x` at `current` / `next` (offset values, `x - min`).
fn with_int(game: &Game, valuation: &mut Valuation, x: &str, current: u32, next: u32) {
    for (k, &id) in int_bits(game, x).iter().enumerate() {
        valuation[id] = [current >> k & 1 == 1, next >> k & 1 == 1];
    }
}

fn verdict_files() -> Vec<String> {
    let tsv = std::fs::read_to_string(corpus("verdicts.tsv")).expect("verdicts.tsv");
    tsv.lines()
        .skip(1)
        .filter_map(|l| l.split('\t').next())
        .filter(|f| !f.is_empty())
        .map(String::from)
        .collect()
}

#[test]
fn every_corpus_file_parses() {
    if external::absent("slugs") {
        return;
    }
    let files = verdict_files();
    assert!(files.len() >= 70, "only {} files listed", files.len());
    let failures: Vec<String> = files
        .iter()
        .filter_map(|f| parse_file(&corpus(f)).err().map(|e| format!("{f}: {e}")))
        .collect();
    assert!(failures.is_empty(), "{}", failures.join("\n\n"));
}

/// Compares our compilation of every `.structuredslugs` in `generated` with the `.slugsin`
/// slugs' compiler made beside it, on random valuations; returns how many files were compared
/// and how often a formula was false and true.
fn match_compiled(generated: &Path) -> (usize, [usize; 2]) {
    let mut checked = 0;
    let mut outcomes = [0usize; 2];
    let mut names: Vec<PathBuf> = std::fs::read_dir(generated)
        .expect("generated/")
        .map(|e| e.expect("entry").path())
        .filter(|p| p.extension().is_some_and(|e| e == "structuredslugs"))
        .collect();
    names.sort();
    for path in names {
        let ours = parse_file(&path).unwrap_or_else(|e| panic!("{e}"));
        let theirs = parse_file(&path.with_extension("slugsin")).unwrap_or_else(|e| panic!("{e}"));
        let file = path
            .file_name()
            .unwrap_or_default()
            .to_string_lossy()
            .to_string();
        assert_eq!(ours.variables, theirs.variables, "{file}: variables");
        let mut rng = Rng(0x9E37_79B9_7F4A_7C15);
        for round in 0..300 {
            let valuation: Valuation = (0..ours.variables.len())
                .map(|_| [rng.bit(), rng.bit()])
                .collect();
            let (mut m1, mut m2) = (HashMap::new(), HashMap::new());
            for ((name, a), (_, b)) in sections(&ours).into_iter().zip(sections(&theirs)) {
                assert_eq!(a.len(), b.len(), "{file}: {name} line count");
                let mut all = (true, true);
                for (k, (fa, fb)) in a.iter().zip(b).enumerate() {
                    let (va, vb) = (eval(fa, &valuation, &mut m1), eval(fb, &valuation, &mut m2));
                    assert_eq!(va, vb, "{file}: {name} formula {k}, valuation {round}");
                    outcomes[usize::from(va)] += 1;
                    all = (all.0 && va, all.1 && vb);
                }
                assert_eq!(all.0, all.1, "{file}: {name} conjunction");
            }
        }
        checked += 1;
    }
    (checked, outcomes)
}

#[test]
fn generated_structured_files_match_slugs_compiled_slugsin() {
    if external::absent("slugs") {
        return;
    }
    let (checked, outcomes) = match_compiled(&corpus("generated"));
    assert!(checked >= 40, "only {checked} generated files");
    // The valuations exercise both outcomes, so agreeing is not trivial.
    assert!(
        outcomes[0] > 10_000 && outcomes[1] > 10_000,
        "outcomes {outcomes:?}"
    );
}

/// The sample's generated file against the `.slugsin` slugs' compiler made of it, in every
/// clone.
#[test]
fn the_sample_generated_file_matches_slugs_compiled_slugsin() {
    let (checked, outcomes) = match_compiled(&external::sample("slugs").join("generated"));
    assert_eq!(checked, 1, "the sample holds one generated pair");
    assert!(
        outcomes[0] > 100 && outcomes[1] > 100,
        "outcomes {outcomes:?}"
    );
}

/// Every file of the sample parses, in every clone: both dialects and slugs' `.txt` examples.
#[test]
fn every_sample_file_parses() {
    let root = external::sample("slugs");
    let mut files = Vec::new();
    let mut stack = vec![root.clone()];
    while let Some(dir) = stack.pop() {
        for entry in std::fs::read_dir(&dir).expect("the sample").flatten() {
            let p = entry.path();
            if p.is_dir() {
                stack.push(p);
            } else if Dialect::from_path(&p).is_some() && !p.ends_with("LICENSE.txt") {
                files.push(p);
            }
        }
    }
    files.sort();
    assert_eq!(files.len(), 7, "{files:?}");
    let failures: Vec<String> = files
        .iter()
        .filter_map(|f| parse_file(f).err().map(|e| format!("{}: {e}", f.display())))
        .collect();
    assert!(failures.is_empty(), "{}", failures.join("\n\n"));
}

const FORMAT_EXAMPLE: &str = "[INPUT]
req
pos:0...2
[OUTPUT]
grant
cnt:1...4
[ENV_INIT]
! req
pos = 0
[SYS_INIT]
! grant
cnt = 1
[ENV_TRANS]
pos' <= pos + 1
req & ! grant -> req'
[SYS_TRANS]
grant' -> req'
(cnt < 4 & grant') -> cnt' = cnt + 1
!grant' -> cnt' = cnt
[ENV_LIVENESS]
pos = 2
[SYS_LIVENESS]
req -> grant
";

#[test]
fn format_example_compiles_like_slugs() {
    let game = structured(FORMAT_EXAMPLE).unwrap_or_else(|e| panic!("{e}"));
    let names: Vec<(&str, Owner)> = game
        .variables
        .iter()
        .map(|v| (v.name.as_str(), v.owner))
        .collect();
    assert_eq!(
        names,
        [
            ("req", Owner::Env),
            ("pos@0.0.2", Owner::Env),
            ("pos@1", Owner::Env),
            ("grant", Owner::Sys),
            ("cnt@0.1.4", Owner::Sys),
            ("cnt@1", Owner::Sys),
        ]
    );
    assert!(game.variables.iter().all(|v| v.domain == 2));
    // pos has 3 values, so a limit is added to ENV_INIT and ENV_TRANS; cnt has 4, so none.
    assert_eq!(game.env_init.len(), 3);
    assert_eq!(game.env_safety.len(), 3);
    assert_eq!(game.sys_init.len(), 2);
    assert_eq!(game.sys_safety.len(), 3);
    assert_eq!((game.env_liveness.len(), game.sys_liveness.len()), (1, 1));
    assert_eq!(game.init_rule, specmend::ir::logic::InitRule::Slugs);
    assert!(game.motion.is_none());
    // The limit `pos' <= 2`: pos' = 3 is excluded, pos' = 2 allowed.
    let limit = &game.env_safety[2];
    let mut v = vec![[false; 2]; game.variables.len()];
    with_int(&game, &mut v, "pos", 0, 3);
    assert!(!eval(limit, &v, &mut HashMap::new()));
    with_int(&game, &mut v, "pos", 0, 2);
    assert!(eval(limit, &v, &mut HashMap::new()));
    // `cnt = 1` holds when cnt's bits are 0 (cnt's minimum is 1).
    assert!(holds(&game, &game.sys_init[1], &[]));
    // `pos' <= pos + 1`: from 1, 2 is allowed.
    with_int(&game, &mut v, "pos", 1, 2);
    assert!(eval(&game.env_safety[0], &v, &mut HashMap::new()));
    with_int(&game, &mut v, "pos", 0, 2);
    assert!(!eval(&game.env_safety[0], &v, &mut HashMap::new()));
}

#[test]
fn implication_is_left_associative() {
    let game = structured("[INPUT]\na\nb\nc\n[SYS_TRANS]\na -> b -> c\n")
        .unwrap_or_else(|e| panic!("{e}"));
    let f = &game.sys_safety[0];
    // (a -> b) -> c is false at a = c = false; a -> (b -> c) would be true.
    assert!(!holds(&game, f, &[]));
    assert!(holds(&game, f, &[("c", [true, false])]));
    assert!(holds(&game, f, &[("a", [true, false])]));
}

#[test]
fn unary_operators_bind_tighter_and_next_primes_its_operand() {
    let game = structured("[INPUT]\na\nb\n[SYS_TRANS]\nX a & b\n! a & b\n")
        .unwrap_or_else(|e| panic!("{e}"));
    let [next_and, not_and] = [&game.sys_safety[0], &game.sys_safety[1]];
    assert!(holds(
        &game,
        next_and,
        &[("a", [false, true]), ("b", [true, false])]
    ));
    assert!(!holds(
        &game,
        next_and,
        &[("a", [true, false]), ("b", [true, false])]
    ));
    assert!(!holds(
        &game,
        next_and,
        &[("a", [false, true]), ("b", [false, true])]
    ));
    assert!(holds(&game, not_and, &[("b", [true, false])]));
    assert!(!holds(&game, not_and, &[]));
}

#[test]
fn addition_does_not_wrap_around() {
    let game = structured("[OUTPUT]\nx:0...3\n[SYS_TRANS]\nx' = x + 1\n")
        .unwrap_or_else(|e| panic!("{e}"));
    let f = &game.sys_safety[0];
    let mut v = vec![[false; 2]; game.variables.len()];
    for next in 0..4 {
        with_int(&game, &mut v, "x", 3, next);
        assert!(!eval(f, &v, &mut HashMap::new()), "x = 3, x' = {next}");
    }
    for current in 0..3 {
        with_int(&game, &mut v, "x", current, current + 1);
        assert!(eval(f, &v, &mut HashMap::new()));
        with_int(&game, &mut v, "x", current, current);
        assert!(!eval(f, &v, &mut HashMap::new()));
    }
}

#[test]
fn comparisons_use_real_values() {
    let game = structured("[INPUT]\ny:2...4\n[ENV_INIT]\ny = 2\n[ENV_TRANS]\ny' > y\ny + 3 >= 7\n")
        .unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(game.variables.len(), 2);
    assert!(holds(&game, &game.env_init[0], &[]));
    let mut v = vec![[false; 2]; 2];
    with_int(&game, &mut v, "y", 1, 0); // y = 3
    assert!(!eval(&game.env_init[0], &v, &mut HashMap::new()));
    assert!(!eval(&game.env_safety[0], &v, &mut HashMap::new()));
    assert!(!eval(&game.env_safety[1], &v, &mut HashMap::new()));
    with_int(&game, &mut v, "y", 2, 1); // y = 4, y' = 3
    assert!(eval(&game.env_safety[1], &v, &mut HashMap::new()));
    // The limits `y <= 4` and `y' <= 4` come last.
    assert_eq!(game.env_init.len(), 2);
    assert_eq!(game.env_safety.len(), 3);
    with_int(&game, &mut v, "y", 3, 3); // offset 3: y = 5
    assert!(!eval(&game.env_init[1], &v, &mut HashMap::new()));
    assert!(!eval(&game.env_safety[2], &v, &mut HashMap::new()));
}

#[test]
fn single_value_integers_have_no_bits() {
    let game = structured("[INPUT]\nz:5...5\n[ENV_INIT]\nz = 5\n[ENV_TRANS]\nz' != 5\n")
        .unwrap_or_else(|e| panic!("{e}"));
    assert!(game.variables.is_empty());
    assert!(holds(&game, &game.env_init[0], &[]));
    assert!(!holds(&game, &game.env_safety[0], &[]));
}

#[test]
fn prefix_lines_pass_through() {
    let source = "[INPUT]\na\nb\nx:0...2\n[OUTPUT]\nc\n[SYS_TRANS]\n& a b\n| ! a c'\n1\n^ x@0.0.2 x@1'\n$ 2 & a b | ? 0 c\n";
    let game = structured(source).unwrap_or_else(|e| panic!("{e}"));
    let s = &game.sys_safety;
    assert!(holds(
        &game,
        &s[0],
        &[("a", [true, false]), ("b", [true, false])]
    ));
    assert!(!holds(&game, &s[0], &[("a", [true, false])]));
    assert!(holds(&game, &s[1], &[]));
    assert!(!holds(&game, &s[1], &[("a", [true, false])]));
    assert!(holds(
        &game,
        &s[1],
        &[("a", [true, false]), ("c", [false, true])]
    ));
    assert!(holds(&game, &s[2], &[]));
    assert!(holds(&game, &s[3], &[("x@1", [false, true])]));
    assert!(!holds(&game, &s[3], &[("x@1", [true, false])]));
    assert!(holds(&game, &s[4], &[("c", [true, false])]));
    assert!(!holds(&game, &s[4], &[("a", [true, false])]));
}

#[test]
fn slugsin_memory_buffers_share_cells() {
    let game = slugsin("[INPUT]\na\nb\n[OUTPUT]\nc\n[SYS_TRANS]\n$ 3 ^ a b & ? 0 c | ? 1 ! ? 0\n")
        .unwrap_or_else(|e| panic!("{e}"));
    let f = &game.sys_safety[0];
    let Formula::Or(cell1, not0) = &**f else {
        panic!("{f:?}")
    };
    let Formula::Not(cell0) = &**not0 else {
        panic!("{not0:?}")
    };
    let Formula::And(shared, _) = &**cell1 else {
        panic!("{cell1:?}")
    };
    assert!(std::sync::Arc::ptr_eq(cell0, shared));
    // (a ^ b) & c | !(a ^ b)
    assert!(holds(&game, f, &[]));
    assert!(!holds(&game, f, &[("a", [true, false])]));
    assert!(holds(
        &game,
        f,
        &[("a", [true, false]), ("c", [true, false])]
    ));
}

fn error_of(result: Result<Game, SlugsError>) -> SlugsError {
    match result {
        Ok(game) => panic!("expected an error, got {} variables", game.variables.len()),
        Err(e) => e,
    }
}

#[test]
fn unknown_names_are_located_and_list_known_names() {
    let e = error_of(structured(
        "[INPUT]\nreq\npos:0...3\n[ENV_TRANS]\nreq & posx' = 2\n",
    ));
    assert_eq!((e.line, e.column), (5, 7), "{e}");
    assert!(e.message.contains("posx'"), "{}", e.message);
    assert!(
        e.message.contains("req") && e.message.contains("pos (integer)"),
        "{}",
        e.message
    );
    assert!(
        e.rendered.starts_with("t.structuredslugs:5:7: error: "),
        "{}",
        e.rendered
    );
    assert!(
        e.rendered.ends_with("5 | req & posx' = 2\n  |       ^"),
        "{}",
        e.rendered
    );
}

#[test]
fn primed_outputs_are_rejected_in_env_trans() {
    let e = error_of(slugsin("[INPUT]\na\n[OUTPUT]\nc\n[ENV_TRANS]\n| a c'\n"));
    assert_eq!((e.line, e.column), (6, 5), "{e}");
    assert!(
        e.message.contains("c'") && e.message.contains("[ENV_TRANS]"),
        "{}",
        e.message
    );
    let e = error_of(structured(
        "[INPUT]\na\n[OUTPUT]\nc\n[ENV_TRANS]\na -> X c\n",
    ));
    assert_eq!((e.line, e.column), (6, 8), "{e}");
    let e = error_of(structured(
        "[INPUT]\na\n[OUTPUT]\nx:0...3\n[ENV_TRANS]\na -> x' = 1\n",
    ));
    assert_eq!((e.line, e.column), (6, 6), "{e}");
    // ENV_INIT takes unprimed inputs only.
    let e = error_of(slugsin("[INPUT]\na\n[OUTPUT]\nc\n[ENV_INIT]\n& a c\n"));
    assert_eq!((e.line, e.column), (6, 5), "{e}");
    let e = error_of(slugsin("[INPUT]\na\n[ENV_INIT]\na'\n"));
    assert_eq!(e.line, 4, "{e}");
    // The liveness sections and SYS_TRANS may use every variable, primed or not.
    let all = "[INPUT]\na\n[OUTPUT]\nc\n[ENV_LIVENESS]\n& a' c'\n[SYS_LIVENESS]\n& a' c'\n[SYS_TRANS]\n& a' c'\n";
    assert!(slugsin(all).is_ok());
}

#[test]
fn slugsin_syntax_errors() {
    let cases: [(&str, usize, usize, &str); 9] = [
        ("a\n[INPUT]\na\n", 1, 1, "before the first section"),
        ("[INPUT]\na\na\n", 3, 1, "declared twice"),
        ("[INPUTS]\n", 1, 1, "[INPUTS]"),
        ("[INPUT]\na\n[SYS_TRANS]\n& a\n", 4, 4, "premature end"),
        ("[INPUT]\na\n[SYS_TRANS]\n& a a # note\n", 4, 7, "stray"),
        ("[INPUT]\na\n[SYS_TRANS]\n$ 2 a ? 2\n", 4, 9, "out of range"),
        (
            "[INPUT]\na\n[SYS_TRANS]\n$ 2 ? 0 a\n",
            4,
            7,
            "not computed yet",
        ),
        (
            "[INPUT]\na\n[SYS_TRANS]\n& a b\n",
            4,
            5,
            "`b` has not been declared",
        ),
        ("[INPUT]\na\n[SYS_TRANS]\n? 0\n", 4, 1, "outside"),
    ];
    for (source, line, column, needle) in cases {
        let e = error_of(slugsin(source));
        assert_eq!((e.line, e.column), (line, column), "{source:?}: {e}");
        assert!(e.message.contains(needle), "{source:?}: {}", e.message);
    }
}

#[test]
fn structured_errors() {
    let cases: [(&str, usize, usize, &str); 12] = [
        ("[INPUT]\na\n[SYS_TRANS]\na ^ a\n", 4, 3, "xor"),
        ("[INPUT]\na\n[SYS_TRANS]\nG a\n", 4, 1, "not supported"),
        ("[INPUT]\na\n[SYS_TRANS]\na U a\n", 4, 3, "not supported"),
        ("[INPUT]\na\n[SYS_TRANS]\na & <> a\n", 4, 5, "not supported"),
        (
            "[INPUT]\nx:0...3\n[SYS_TRANS]\nx * 2 = 1\n",
            4,
            3,
            "not supported",
        ),
        (
            "[INPUT]\nx:0...3\n[SYS_TRANS]\nx - 1 = 1\n",
            4,
            3,
            "not supported",
        ),
        ("[INPUT]\na\n[SYS_TRANS]\nX X a\n", 4, 3, "nested"),
        ("[INPUT]\na\n[SYS_TRANS]\nX (a')\n", 4, 4, "nested"),
        (
            "[INPUT]\na\n[SYS_TRANS]\na & b # c\n",
            4,
            5,
            "unknown name `b`",
        ),
        ("[INPUT]\na\n[SYS_TRANS]\na & a # c\n", 4, 7, "comment"),
        ("[INPUT]\nx:0...3\n[SYS_TRANS]\nx\n", 4, 2, "comparison"),
        ("[INPUT]\na'\n", 2, 2, "must not contain"),
    ];
    for (source, line, column, needle) in cases {
        let e = error_of(structured(source));
        assert_eq!((e.line, e.column), (line, column), "{source:?}: {e}");
        assert!(e.message.contains(needle), "{source:?}: {}", e.message);
    }
    // A formula line starting with `[` is a section header, as in the compiler.
    let e = error_of(structured("[INPUT]\na\n[SYS_TRANS]\n[] a\na\n"));
    assert_eq!((e.line, e.column), (4, 1), "{e}");
    // Lines before the first header are dropped, as the compiler drops them.
    assert!(structured("junk here\n[INPUT]\na\n").is_ok());
    // A negative minimum compiles, but compiler.py loops on it in expressions.
    assert!(structured("[INPUT]\nx:-2...3\n").is_ok());
    let e = error_of(structured("[INPUT]\nx:-2...3\n[ENV_INIT]\nx = 0\n"));
    assert!(e.message.contains("negative"), "{}", e.message);
}

#[test]
fn operator_spellings() {
    let source = "[INPUT]\na\nb\nx:0...7\n[SYS_TRANS]\na /\\ b \\/ ~a\na && b || a --> b <--> TRUE\n((x)) + (1 + 2) = 3 & [a | FALSE]\nnext(a) & () b\nx >= 2 & x <= 5 & x != 3 & x > 1 & x < 6\n";
    let game = structured(source).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(game.sys_safety.len(), 5);
    let s = &game.sys_safety;
    assert!(holds(&game, &s[0], &[]));
    assert!(!holds(&game, &s[0], &[("a", [true, false])]));
    assert!(holds(
        &game,
        &s[3],
        &[("a", [false, true]), ("b", [false, true])]
    ));
    let mut v = vec![[false; 2]; game.variables.len()];
    for x in 0..8 {
        with_int(&game, &mut v, "x", x, 0);
        v[0] = [true, false];
        assert_eq!(eval(&s[2], &v, &mut HashMap::new()), x == 0, "x = {x}");
        assert_eq!(
            eval(&s[4], &v, &mut HashMap::new()),
            [2, 4, 5].contains(&x),
            "x = {x}"
        );
    }
}

#[test]
fn dialect_from_path() {
    let d = |p: &str| Dialect::from_path(Path::new(p));
    assert_eq!(d("a/b.structuredslugs"), Some(Dialect::Structured));
    assert_eq!(d("b.structureslugs"), Some(Dialect::Structured));
    assert_eq!(d("b.slugsin"), Some(Dialect::Slugsin));
    assert_eq!(d("b.txt"), Some(Dialect::Slugsin));
    assert_eq!(d("b.toml"), None);
    assert_eq!(d("slugsin"), None);
}

fn both_dialects(source: &str) {
    let _ = structured(source);
    let _ = slugsin(source);
}

#[test]
fn truncated_files_do_not_panic() {
    // Every file is in the sample too, so this runs in every clone.
    for file in [
        "examples/specification_debugging_examples/multi_robot_scenario.structuredslugs",
        "generated/moving_obstacle_8x8_1glitches.structuredslugs",
        "generated/moving_obstacle_8x8_1glitches.slugsin",
        "examples/baby_network.slugsin",
    ] {
        let path = external::file("slugs", file).expect("a file of the sample");
        let source = std::fs::read_to_string(path).expect("corpus file");
        let cuts: Vec<usize> = (0..=400).map(|k| source.len() * k / 400).collect();
        for cut in cuts {
            let cut = (0..=cut)
                .rev()
                .find(|&c| source.is_char_boundary(c))
                .unwrap_or(0);
            both_dialects(&source[..cut]);
        }
    }
}

#[test]
fn random_inputs_do_not_panic() {
    let mut rng = Rng(0x0123_4567_89AB_CDEF);
    let alphabet: Vec<char> = "[]()!&|^$?'@:.-<>=+*~/\\#01234 \n\tabcxyXGFUWTRUEFALSE_"
        .chars()
        .collect();
    let headers = [
        "[INPUT]\n",
        "[OUTPUT]\n",
        "[SYS_TRANS]\n",
        "[ENV_TRANS]\n",
        "[ENV_INIT]\n",
        "a\n",
        "x:0...5\n",
    ];
    for round in 0..600 {
        let mut s = String::new();
        if round % 2 == 0 {
            for h in headers {
                if rng.bit() {
                    s.push_str(h);
                }
            }
        }
        let len = rng.next() % 120;
        for _ in 0..len {
            if round % 3 == 0 {
                s.push(char::from(u8::try_from(rng.next() % 128).unwrap_or(b'?')));
            } else {
                s.push(alphabet[usize::try_from(rng.next()).unwrap_or(0) % alphabet.len()]);
            }
        }
        both_dialects(&s);
        let bytes: Vec<u8> = (0..len)
            .map(|_| u8::try_from(rng.next() % 256).unwrap_or(0))
            .collect();
        both_dialects(&String::from_utf8_lossy(&bytes));
    }
}

#[test]
fn deep_nesting_does_not_overflow() {
    let n = 100_000;
    let deep_brackets = format!(
        "[INPUT]\na\n[SYS_TRANS]\n{}a{}\n",
        "(".repeat(n),
        ")".repeat(n)
    );
    let e = error_of(structured(&deep_brackets));
    assert!(e.message.contains("nested"), "{}", e.message);
    let deep_numbers = format!(
        "[INPUT]\nx:0...3\n[SYS_TRANS]\n{}x{} = 1\n",
        "(".repeat(n),
        ")".repeat(n)
    );
    assert!(structured(&deep_numbers).is_err());
    // Prefix and infix chains: deeper than 10,000 operators is refused, not overflowed.
    for depth in [9_000, n] {
        let ok = depth < 10_000;
        let negations = format!("[INPUT]\na\n[SYS_TRANS]\n{}a\n", "! ".repeat(depth));
        assert_eq!(
            structured(&negations).is_ok(),
            ok,
            "{depth} prefix negations"
        );
        assert_eq!(slugsin(&negations).is_ok(), ok, "{depth} prefix negations");
        let infix_negations = format!("[INPUT]\na\n[SYS_TRANS]\n{}a\n", "!".repeat(depth));
        assert_eq!(
            structured(&infix_negations).is_ok(),
            ok,
            "{depth} infix negations"
        );
        let ands = format!(
            "[INPUT]\na\n[SYS_TRANS]\n{}a{}\n",
            "& ".repeat(depth),
            " a".repeat(depth)
        );
        assert_eq!(slugsin(&ands).is_ok(), ok, "{depth} prefix conjunctions");
        let chain = format!("[INPUT]\na\n[SYS_TRANS]\na{}\n", " & a".repeat(depth));
        assert_eq!(structured(&chain).is_ok(), ok, "{depth} infix conjunctions");
        let cells: String = (1..depth).map(|k| format!(" ! ? {}", k - 1)).collect();
        let buffer = format!("[INPUT]\na\n[SYS_TRANS]\n$ {depth} a{cells}\n");
        assert_eq!(slugsin(&buffer).is_ok(), ok, "{depth} chained cells");
    }
    let buffers = format!("[INPUT]\na\n[SYS_TRANS]\n{}a\n", "$ 1 ".repeat(n));
    assert!(slugsin(&buffers).is_ok());
    let long_sum = format!(
        "[INPUT]\nx:0...3\n[SYS_TRANS]\nx{} = 1\n",
        " + x".repeat(200)
    );
    assert!(structured(&long_sum).is_ok());
}

/// A `$` buffer whose entries refer to earlier ones twice each (`& ? k ? k`) is a formula graph of
/// 41 nodes whose tree has 2^40 leaves (shared entries must not be expanded): every pass walks the
/// graph, not the tree, so the file is decided at once. Its transition rule is `a & b` in the
/// current state, which the environment breaks by starting with `a` false: unrealizable.
#[test]
fn a_buffer_that_shares_its_entries_is_read_as_a_graph() {
    let mut entries = vec!["& a b".to_string()];
    entries.extend((0..40).map(|k| format!("& ? {k} ? {k}")));
    let text = format!(
        "[INPUT]\na\nc\n\n[OUTPUT]\nb\n\n[SYS_TRANS]\n$ {} {}\n\n[SYS_LIVENESS]\nb\n",
        entries.len(),
        entries.join(" ")
    );
    let report = specmend::check::check_source(&text, Path::new("shared.slugsin")).unwrap();
    assert!(!report.realizable);
    // Without the shared conjunction the same file is realizable: the buffer is what decides.
    let free = text.replace(&format!("$ {} {}", entries.len(), entries.join(" ")), "1");
    assert!(
        specmend::check::check_source(&free, Path::new("free.slugsin"))
            .unwrap()
            .realizable
    );
}
