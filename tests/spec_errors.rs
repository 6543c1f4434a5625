//! The spec parser: the paper's example, every class of error located in the file, and inputs
//! that must never make it panic.

use std::path::Path;

use specmend::spec::{self, Command, Expr, Robot, SpecError, Symbol, Task, Warning};

const EXAMPLE: &str = include_str!("../specs/paper_example1.toml");

/// A spec using every feature of the format.
const FULL: &str = r#"# Every feature.
name = 'full'

[workspace]
cell = 2
map = [
  "AAb#",
  "..b.",
  "c..c",
]

[workspace.regions]
left = "A."
bend = 'b'
corners = "cA"

[robot]
model = "grid"
commands = ["N", "S", "E", "W", "stay"]
slip = 1

[robot.moves]
x1 = ["E", "stay"]
x12 = []

[env]
inputs = ["door", "light"]
init = "!door"
safety = ["left & door -> door'", "(door & light)' -> bend", "light"]
liveness = ["!light | x5"]

[sys]
init = ["bend <-> x3", "!corners"]
safety = '''
  (left & E)' -> !(x2 & stay)'
'''
liveness = ["corners", "door -> left", "true"]
"#;

fn parse(source: &str) -> Result<(Task, Vec<Warning>), SpecError> {
    spec::parse(source, Path::new("specs/t.toml"))
}

fn err(source: &str) -> SpecError {
    match parse(source) {
        Ok(_) => panic!("expected an error for:\n{source}"),
        Err(e) => e,
    }
}

/// The example with `from` replaced by `to` (which must occur).
fn example_with(from: &str, to: &str) -> String {
    assert!(EXAMPLE.contains(from), "{from:?} not in the example");
    EXAMPLE.replacen(from, to, 1)
}

/// Line and column (1-based, characters) of the first occurrence of `needle`, plus `skip`
/// characters.
fn at(source: &str, needle: &str, skip: usize) -> (usize, usize) {
    let offset = source.find(needle).expect("needle occurs");
    let before = &source[..offset];
    let line = before.matches('\n').count() + 1;
    let line_start = before.rfind('\n').map_or(0, |i| i + 1);
    (line, source[line_start..offset].chars().count() + 1 + skip)
}

fn assert_error(source: &str, needle: &str, skip: usize, parts: &[&str]) -> SpecError {
    let e = err(source);
    assert_eq!(
        (e.line, e.column),
        at(source, needle, skip),
        "wrong place for:\n{}",
        e.rendered
    );
    for part in parts {
        assert!(
            e.rendered.contains(part),
            "{part:?} not in:\n{}",
            e.rendered
        );
    }
    assert!(
        e.rendered
            .starts_with(&format!("specs/t.toml:{}:{}: error: ", e.line, e.column))
    );
    e
}

fn name(symbol: Symbol, primed: bool) -> Expr {
    Expr::Name {
        symbol,
        primed,
        span: spec::Span::default(),
    }
}

/// The expression with every span zeroed, for comparing shapes.
fn shape(e: &Expr) -> Expr {
    let b = |e: &Expr| Box::new(shape(e));
    match e {
        Expr::Const(v, _) => Expr::Const(*v, spec::Span::default()),
        Expr::Name { symbol, primed, .. } => name(*symbol, *primed),
        Expr::Not(a) => Expr::Not(b(a)),
        Expr::And(x, y) => Expr::And(b(x), b(y)),
        Expr::Or(x, y) => Expr::Or(b(x), b(y)),
        Expr::Implies(x, y) => Expr::Implies(b(x), b(y)),
        Expr::Iff(x, y) => Expr::Iff(b(x), b(y)),
        Expr::Next(a, _) => Expr::Next(b(a), spec::Span::default()),
    }
}

#[test]
fn the_paper_example_parses() {
    let (task, warnings) = parse(EXAMPLE).unwrap();
    assert!(warnings.is_empty());
    assert_eq!(task.name, "paper-example-1");
    let ws = &task.workspace;
    assert_eq!((ws.rows, ws.cols, ws.cell_size), (4, 4, 1.0));
    assert!(ws.obstacles.is_empty());
    assert_eq!(ws.regions.len(), 2);
    assert_eq!(ws.regions[0].name, "r2");
    assert_eq!(ws.regions[0].chars, vec!['B']);
    assert_eq!(ws.regions[0].cells, vec![8, 12]);
    assert_eq!(ws.regions[1].name, "r1");
    assert_eq!(ws.regions[1].cells.len(), 14);
    let Robot::Grid(grid) = &task.robot else {
        panic!("a grid")
    };
    assert_eq!(
        grid.commands,
        vec![Command::N, Command::S, Command::E, Command::W]
    );
    assert_eq!(grid.slip, 0);
    assert_eq!(grid.moves.len(), 16);
    assert_eq!(grid.moves[&0], vec![Command::S]);
    assert_eq!(grid.moves[&5], vec![Command::N, Command::W]);
    assert_eq!(grid.moves[&15], vec![Command::N]);
    assert_eq!(task.inputs, vec!["sen"]);
    assert!(task.env.init.is_empty() && task.sys.init.is_empty());

    let safety = &task.env.safety[0];
    assert_eq!(safety.text, "r2 -> !sen'");
    let start = EXAMPLE.find("r2 -> !sen'").unwrap();
    assert_eq!(safety.span.start, start);
    assert_eq!(
        shape(&safety.expr),
        Expr::Implies(
            Box::new(name(Symbol::Region(0), false)),
            Box::new(Expr::Not(Box::new(name(Symbol::Input(0), true))))
        )
    );
    // Spans are in the file.
    let Expr::Implies(r2, _) = &safety.expr else {
        panic!()
    };
    let Expr::Name { span, .. } = **r2 else {
        panic!()
    };
    assert_eq!(&EXAMPLE[span.start..span.end], "r2");

    assert_eq!(
        shape(&task.sys.safety[0].expr),
        Expr::Implies(
            Box::new(name(Symbol::Input(0), true)),
            Box::new(Expr::Not(Box::new(name(Symbol::Region(0), true))))
        )
    );
    assert_eq!(
        shape(&task.env.liveness[0].expr),
        Expr::Not(Box::new(name(Symbol::Input(0), false)))
    );
    assert_eq!(
        shape(&task.sys.liveness[0].expr),
        name(Symbol::Region(0), false)
    );
}

#[test]
fn every_feature_parses() {
    let (task, warnings) = parse(FULL).unwrap();
    assert_eq!(warnings.len(), 1, "{warnings:?}");
    assert!(warnings[0].message.contains("warning:"));
    let ws = &task.workspace;
    assert_eq!((ws.rows, ws.cols, ws.cell_size), (3, 4, 2.0));
    assert_eq!(ws.obstacles, vec![3]);
    let regions: Vec<(&str, &[u32])> = ws
        .regions
        .iter()
        .map(|r| (r.name.as_str(), r.cells.as_slice()))
        .collect();
    assert_eq!(
        regions,
        vec![
            ("left", &[0, 1, 4, 5, 7, 9, 10][..]),
            ("bend", &[2, 6][..]),
            ("corners", &[0, 1, 8, 11][..]),
        ]
    );
    let Robot::Grid(grid) = &task.robot else {
        panic!("a grid")
    };
    assert_eq!(grid.commands, Command::ALL.to_vec());
    assert_eq!(grid.slip, 1);
    assert_eq!(grid.moves[&0], vec![Command::E, Command::Stay]);
    assert_eq!(grid.moves[&11], Vec::<Command>::new());
    assert_eq!(task.inputs, vec!["door", "light"]);
    assert_eq!(task.env.init.len(), 1);
    assert_eq!(task.env.safety.len(), 3);
    assert_eq!(
        shape(&task.env.safety[1].expr),
        Expr::Implies(
            Box::new(Expr::Next(
                Box::new(Expr::And(
                    Box::new(name(Symbol::Input(0), false)),
                    Box::new(name(Symbol::Input(1), false))
                )),
                spec::Span::default()
            )),
            Box::new(name(Symbol::Region(1), false))
        )
    );
    assert_eq!(
        shape(&task.sys.init[0].expr),
        Expr::Iff(
            Box::new(name(Symbol::Region(1), false)),
            Box::new(name(Symbol::Cell(2), false))
        )
    );
    assert_eq!(task.sys.safety.len(), 1);
    assert!(matches!(
        shape(&task.sys.safety[0].expr),
        Expr::Implies(_, b) if matches!(&*b, Expr::Not(n) if matches!(&**n, Expr::Next(..)))
    ));
    assert_eq!(task.sys.liveness.len(), 3);
    assert_eq!(
        shape(&task.env.liveness[0].expr),
        Expr::Or(
            Box::new(Expr::Not(Box::new(name(Symbol::Input(1), false)))),
            Box::new(name(Symbol::Cell(4), false))
        )
    );

    let continuous = FULL
        .replace(
            "model = \"grid\"\ncommands = [\"N\", \"S\", \"E\", \"W\", \"stay\"]\nslip = 1\n\n[robot.moves]\nx1 = [\"E\", \"stay\"]\nx12 = []",
            "model = \"unicycle\"\ntau = 0.35\neta = [0.1, 0.1, 0.1]\nmu = [0.2, 0.5]\nv = [0.2, 0.6]\nomega = [-1, 1]\nepsilon = 0.25",
        )
        .replace("(left & E)' -> !(x2 & stay)'", "left' -> x2'");
    let (task, _) = parse(&continuous).unwrap();
    let Robot::Continuous(robot) = &task.robot else {
        panic!("{:?}", task.robot);
    };
    assert_eq!(robot.model, "unicycle");
    assert_eq!(robot.eta, vec![0.1, 0.1, 0.1]);
    assert_eq!(robot.input_bounds, vec![(0.2, 0.6), (-1.0, 1.0)]);
    assert!(
        robot.progress,
        "progress is on by default for continuous models"
    );
    // ε below b·τ (0.6 m/s × 0.35 s = 0.21 m) is an error that says so.
    let low = continuous.replace("epsilon = 0.25", "epsilon = 0.2");
    assert_error(&low, "0.2\n", 0, &["b·τ", "0.2100"]);
}

#[test]
fn toml_syntax_errors_are_located() {
    let src = example_with("cell = 1.0", "cell = = 1.0");
    assert_error(&src, "= 1.0", 0, &["error:", "cell = = 1.0", "^"]);
    let src = example_with("liveness = [\"r2\"]", "liveness = [\"r2\"]\nliveness = []");
    assert_error(&src, "liveness = []", 0, &["duplicate key"]);
}

#[test]
fn an_empty_file_lacks_a_workspace() {
    let e = err("");
    assert_eq!((e.line, e.column), (1, 1));
    assert!(e.message.contains("missing [workspace]"), "{}", e.rendered);
    let e = err("# only a comment\n");
    assert!(e.message.contains("missing [workspace]"));
}

#[test]
fn unknown_keys_list_the_known_ones() {
    let src = example_with("liveness = [\"!sen\"]", "livenes = [\"!sen\"]");
    assert_error(
        &src,
        "livenes =",
        0,
        &[
            "unknown key `livenes` in [env]",
            "did you mean `liveness`?",
            "expected one of: inputs, init, safety, liveness",
        ],
    );
    let src = example_with("cell = 1.0", "cell = 1.0\nsize = 3");
    assert_error(
        &src,
        "size",
        0,
        &["unknown key `size` in [workspace]", "cell, map, regions"],
    );
    let src = example_with("[env]", "[environment]");
    assert_error(
        &src,
        "environment",
        0,
        &["unknown key `environment` at the top level"],
    );
    let src = example_with("commands = [", "speed = 1\ncommands = [");
    assert_error(&src, "speed", 0, &["unknown key `speed` in [robot]"]);
}

#[test]
fn wrong_types_name_the_expected_type() {
    let src = example_with("cell = 1.0", "cell = \"1.0\"");
    assert_error(
        &src,
        "\"1.0\"",
        0,
        &["`cell` in [workspace] must be a number, found a string"],
    );
    let src = example_with("inputs = [\"sen\"]", "inputs = \"sen\"");
    assert_error(&src, "\"sen\"", 0, &["must be an array, found a string"]);
    let src = example_with("liveness = [\"!sen\"]", "liveness = [1]");
    assert_error(&src, "[1]", 1, &["must be a string, found an integer"]);
    let src = example_with("liveness = [\"r2\"]", "liveness = true");
    assert_error(
        &src,
        "true",
        0,
        &["a string or an array of strings, found a boolean"],
    );
    let src = example_with(
        "commands = [\"N\", \"S\", \"E\", \"W\"]",
        "commands = [\"N\"]\nslip = 1.5",
    );
    assert_error(
        &src,
        "1.5",
        0,
        &["`slip` in [robot] must be a non-negative integer, found a float"],
    );
    let src = example_with(
        "commands = [\"N\", \"S\", \"E\", \"W\"]",
        "commands = [\"N\"]\nslip = -1",
    );
    assert_error(&src, "= -1", 2, &["non-negative integer"]);
    let src = format!(
        "workspace = 3\n{}",
        &EXAMPLE[EXAMPLE.find("[robot]").unwrap()..]
    );
    assert_error(
        &src,
        "3",
        0,
        &["`workspace` must be a table, found an integer"],
    );
}

#[test]
fn workspace_errors() {
    let src = example_with("cell = 1.0", "cell = 0");
    assert_error(&src, "0\n", 0, &["positive number"]);
    let src = example_with("cell = 1.0", "cell = -2.5");
    assert_error(&src, "-2.5", 0, &["positive number"]);
    let src = example_with("\"B...\",\n]", "\"B..\",\n]");
    assert_error(
        &src,
        "\"B..\"",
        4,
        &[
            "map row 4 is 3 characters wide; row 1 is 4",
            "one character is missing here",
        ],
    );
    let src = example_with(
        "map = [\n  \"....\",\n  \"....\",\n  \"B...\",\n  \"B...\",\n]",
        "map = []",
    );
    assert_error(&src, "[]", 0, &["`map` in [workspace] is empty"]);
    let src = example_with(
        "  \"....\",\n  \"....\",\n  \"B",
        "  \"\",\n  \"....\",\n  \"B",
    );
    assert_error(&src, "\"\"", 0, &["map row 1 is empty"]);
    let src = example_with("r2 = \"B\"", "r2 = \"B#\"");
    assert_error(&src, "B#", 1, &["region `r2` cannot contain `#`"]);
    let src = example_with("r2 = \"B\"", "r2 = \"BZ\"");
    assert_error(&src, "BZ", 1, &["region `r2`: the map has no `Z`", "^\n"]);
    let src = example_with("r2 = \"B\"", "r2 = \"\"");
    assert_error(&src, "\"\", r1", 0, &["region `r2` has no map characters"]);
    let src = example_with("cell = 1.0\n", "");
    assert_error(&src, "[workspace]", 0, &["[workspace] has no `cell`"]);
}

#[test]
fn robot_errors() {
    let src = example_with("model = \"grid\"", "model = \"tank\"");
    assert_error(
        &src,
        "\"tank\"",
        0,
        &[
            "unknown robot model `tank`",
            "\"grid\", \"unicycle\", \"double-integrator\"",
        ],
    );
    let src = example_with("[\"N\", \"S\", \"E\", \"W\"]", "[\"N\", \"S\", \"N\"]");
    assert_error(&src, "\"N\"]", 0, &["command `N` is listed twice"]);
    let src = example_with("[\"N\", \"S\", \"E\", \"W\"]", "[\"N\", \"up\"]");
    assert_error(
        &src,
        "\"up\"",
        0,
        &["unknown command `up`", "N, S, E, W, stay"],
    );
    let src = example_with("x16 = [\"N\"]", "x17 = [\"N\"]");
    assert_error(
        &src,
        "x17",
        0,
        &["[robot.moves] key `x17` is not a cell", "x1..x16"],
    );
    let src = example_with("x16 = [\"N\"]", "x16 = [\"stay\"]");
    assert_error(
        &src,
        "\"stay\"",
        0,
        &["command `stay` is not in [robot] commands"],
    );
    let src = example_with("x16 = [\"N\"]", "x16 = [\"N\", \"N\"]");
    assert_error(&src, "\"N\"]\n\n[env]", 0, &["listed twice for x16"]);
    let src = example_with("model = \"grid\"\n", "");
    assert_error(&src, "[robot]", 0, &["[robot] has no `model`"]);
}

#[test]
fn unknown_names_show_a_caret_and_the_known_names() {
    let src = example_with("safety = [\"r2 -> !sen'\"]", "safety = [\"r2 -> !sne'\"]");
    let e = assert_error(&src, "sne'", 0, &["unknown name `sne`"]);
    let line = e.line;
    let expected = format!(
        "specs/t.toml:{line}:19: error: unknown name `sne`\n   |\n{line} | safety = [\"r2 -> !sne'\"]\n   |                   ^^^\n   = expected one of: inputs sen; regions r2, r1; commands N, S, E, W; cells x1..x16"
    );
    assert_eq!(e.rendered, expected);

    let src = example_with("liveness = [\"r2\"]", "liveness = [\"x17\"]");
    assert_error(
        &src,
        "x17",
        0,
        &["no cell `x17`: the map has cells x1..x16"],
    );
    let src = example_with("liveness = [\"r2\"]", "liveness = [\"r2 & stay\"]");
    assert_error(
        &src,
        "stay",
        0,
        &["command `stay` cannot be used here: it is not in [robot] commands"],
    );
}

#[test]
fn names_that_mean_two_things() {
    let src = example_with("inputs = [\"sen\"]", "inputs = [\"sen\", \"r2\"]");
    assert_error(&src, "r2\"]", 0, &["input `r2` has the name of a region"]);
    let src = example_with("inputs = [\"sen\"]", "inputs = [\"x3\"]");
    assert_error(&src, "\"x3\"]", 1, &["names x<number> are cell names"]);
    let src = example_with("inputs = [\"sen\"]", "inputs = [\"N\"]");
    assert_error(&src, "N\"]\nsafety", 0, &["it is a command name"]);
    let src = example_with("inputs = [\"sen\"]", "inputs = [\"true\"]");
    assert_error(&src, "true\"]", 0, &["it is a constant"]);
    let src = example_with("inputs = [\"sen\"]", "inputs = [\"sen\", \"sen\"]");
    assert_error(&src, "sen\"]\nsafety", 0, &["input `sen` is listed twice"]);
    let src = example_with("inputs = [\"sen\"]", "inputs = [\"my sensor\"]");
    assert_error(&src, "my sensor", 0, &["not a name formulas can use"]);
    let src = example_with("r2 = \"B\"", "false = \"B\"");
    assert_error(&src, "false =", 0, &["a region cannot be called `false`"]);
    let src = example_with("r2 = \"B\"", "S = \"B\"");
    assert_error(&src, "S = \"B\"", 0, &["a region cannot be called `S`"]);
}

#[test]
fn formula_syntax_errors() {
    let cases: [(&str, &str, usize, &str); 7] = [
        ("r2''", "r2''", 3, "nested next"),
        ("(r2')'", "(r2')'", 5, "nested next"),
        ("(r2 & (sen)')'", "(r2 & (sen)')'", 13, "nested next"),
        ("r2 &", "r2 &", 4, "unexpected end of formula"),
        ("(r2 | sen", "(r2 | sen", 0, "unclosed `(`"),
        ("r2 $ sen", "r2 $ sen", 3, "unexpected character `$`"),
        ("r2 sen", "r2 sen", 3, "expected an operator"),
    ];
    for (formula, needle, skip, message) in cases {
        let src = example_with(
            "liveness = [\"r2\"]",
            &format!("liveness = [\"{formula}\"]"),
        );
        assert_error(&src, needle, skip, &[message]);
    }
    let deep = format!("{}r2{}", "(".repeat(300), ")".repeat(300));
    let src = example_with("liveness = [\"r2\"]", &format!("liveness = [\"{deep}\"]"));
    let e = err(&src);
    assert!(e.message.contains("nested too deeply"), "{}", e.message);
}

#[test]
fn escaped_strings_point_at_the_string() {
    let src = example_with("liveness = [\"r2\"]", "liveness = [\"r2 &\\t bad\"]");
    assert_error(&src, "\"r2 &\\t", 0, &["unknown name `bad`"]);
    // Literal and multi-line strings map exactly.
    let src = example_with("liveness = [\"r2\"]", "liveness = ['r2 & bad']");
    assert_error(&src, "bad", 0, &["unknown name `bad`"]);
    let src = example_with(
        "liveness = [\"r2\"]",
        "liveness = \"\"\"\nr2 &\n  bad\"\"\"",
    );
    assert_error(&src, "bad", 0, &["unknown name `bad`"]);
}

#[test]
fn section_rules() {
    let src = example_with("[env]\n", "[env]\ninit = \"!sen'\"\n");
    assert_error(&src, "sen'\"\n", 0, &["env init may not use `'`"]);
    let src = example_with("[sys]\n", "[sys]\ninit = [\"r1\", \"!N\"]\n");
    assert_error(
        &src,
        "!N\"]",
        1,
        &[
            "sys init may not mention command `N`",
            "no command is active",
        ],
    );
    let src = example_with("[sys]\n", "[sys]\ninit = \"(r1)'\"\n");
    assert_error(&src, "(r1)'", 0, &["sys init may not use `'`"]);
    let src = example_with("safety = [\"r2 -> !sen'\"]", "safety = [\"r2 -> !r1'\"]");
    assert_error(
        &src,
        "r1'",
        0,
        &["env safety may prime only inputs; `r1` is a region"],
    );
    let src = example_with(
        "safety = [\"r2 -> !sen'\"]",
        "safety = [\"r2 -> !(sen & x4)'\"]",
    );
    assert_error(
        &src,
        "x4)",
        0,
        &["env safety may prime only inputs; `x4` is a cell"],
    );
    // A distance to a region is where the robot is, not an input (it used to pass this
    // check and stop the engine with a panic).
    let src = example_with(
        "safety = [\"r2 -> !sen'\"]",
        "safety = [\"near(r2, 1.0)' -> sen'\"]",
    );
    assert_error(
        &src,
        "near(r2",
        0,
        &[
            "env safety may prime only inputs",
            "is a distance to a region",
        ],
    );
    let src = example_with("safety = [\"r2 -> !sen'\"]", "safety = [\"S' -> sen'\"]");
    assert_error(&src, "S'", 0, &["`S` is a command"]);
    // sys safety and liveness may prime anything.
    let src = example_with("liveness = [\"r2\"]", "liveness = [\"(r2 & N)' | x3'\"]");
    assert!(parse(&src).is_ok());
}

#[test]
fn env_safety_without_a_prime_warns() {
    let src = example_with("safety = [\"r2 -> !sen'\"]", "safety = [\"r2 -> !sen\"]");
    let (_, warnings) = parse(&src).unwrap();
    assert_eq!(warnings.len(), 1);
    let (line, column) = at(&src, "r2 -> !sen\"", 0);
    let w = &warnings[0].message;
    assert!(
        w.starts_with(&format!("specs/t.toml:{line}:{column}: warning: env safety formula has no primed name: it only restricts the current position; did you forget a `'`?")),
        "{w}"
    );
    assert!(
        w.contains("^^^^^^^^^^\n") || w.ends_with("^^^^^^^^^^"),
        "{w}"
    );
}

/// A small xorshift generator, so the random inputs are the same on every run.
struct XorShift(u64);

impl XorShift {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        self.0
    }
}

fn no_panic(source: &str) {
    // Either answer is fine; reaching here without a panic is the test. A rendered error
    // always names its place.
    if let Err(e) = parse(source) {
        assert!(e.line >= 1 && e.column >= 1);
        assert!(e.rendered.contains("error:"));
    }
}

#[test]
fn never_panics_on_truncated_or_random_input() {
    for text in [EXAMPLE, FULL] {
        for (i, _) in text.char_indices() {
            no_panic(&text[..i]);
        }
    }
    let alphabet: Vec<char> = "[]{}=\"'#.,\n -><!&|()x1rsen_ABéN".chars().collect();
    for seed in 1..=40u64 {
        let mut rng = XorShift(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15));
        let bytes: Vec<u8> = (0..400).map(|_| rng.next() as u8).collect();
        no_panic(&String::from_utf8_lossy(&bytes));
        // Random edits of the example: more likely to reach the later stages.
        let mut chars: Vec<char> = FULL.chars().collect();
        for _ in 0..3 {
            let at = (rng.next() as usize) % chars.len();
            let c = alphabet[(rng.next() as usize) % alphabet.len()];
            if rng.next().is_multiple_of(2) {
                chars[at] = c;
            } else {
                chars.insert(at, c);
            }
        }
        no_panic(&chars.into_iter().collect::<String>());
    }
    // Random formulas in env safety.
    let tokens = [
        "sen", "r2", "x3", "N", "'", "!", "&", "|", "->", "<->", "(", ")", "true", " ",
    ];
    for seed in 1..=300u64 {
        let mut rng = XorShift(seed);
        let formula: String = (0..1 + rng.next() % 12)
            .map(|_| tokens[(rng.next() as usize) % tokens.len()])
            .collect::<Vec<_>>()
            .join(" ");
        no_panic(&example_with("r2 -> !sen'", &formula));
    }
}

#[test]
fn never_panics_on_huge_input() {
    // A 5 MB formula: a long flat conjunction is read (a balanced tree, no nesting), and
    // the same run under 300 parentheses is refused for its depth; a long name is unknown.
    let long = vec!["sen'"; 1_000_000].join(" & ");
    assert!(parse(&example_with("r2 -> !sen'", &long)).is_ok());
    let wrapped = format!("{}{long}{}", "(".repeat(300), ")".repeat(300));
    let e = err(&example_with("r2 -> !sen'", &wrapped));
    assert!(e.message.contains("nested too deeply"));
    let name = "a".repeat(5_000_000);
    let e = err(&example_with("r2 -> !sen'", &name));
    assert!(e.message.contains("unknown name"));
    assert!(e.rendered.len() < 2_000, "the shown line is windowed");
    // 100k nested parentheses.
    let parens = format!("{}sen'{}", "(".repeat(100_000), ")".repeat(100_000));
    let e = err(&example_with("r2 -> !sen'", &parens));
    assert!(e.message.contains("nested too deeply"));
    let nots = format!("{}sen'", "!".repeat(100_000));
    assert!(
        err(&example_with("r2 -> !sen'", &nots))
            .message
            .contains("nested too deeply")
    );
    // A 3000 x 3000 map is refused by its size.
    let row = format!("  \"{}\",\n", ".".repeat(3000));
    let map = format!("map = [\n{}]", row.repeat(3000));
    let start = EXAMPLE.find("map = [").unwrap();
    let end = start + EXAMPLE[start..].find(']').unwrap() + 1;
    let src = format!("{}{}{}", &EXAMPLE[..start], map, &EXAMPLE[end..]);
    let e = err(&src);
    assert!(
        e.message.contains("more than the 1000000 cells"),
        "{}",
        e.message
    );
    // The largest accepted map still parses.
    let row = format!("  \"{}\",\n", ".".repeat(1000));
    let map = format!("map = [\n{}]", row.repeat(1000));
    let src =
        format!("{}{}{}", &EXAMPLE[..start], map, &EXAMPLE[end..]).replace("r2 = \"B\", ", "");
    let src = src
        .replace("r2 -> !sen'", "sen'")
        .replace("sen' -> !r2'", "true")
        .replace("liveness = [\"r2\"]", "");
    let (task, _) = parse(&src).unwrap();
    assert_eq!(task.workspace.rows * task.workspace.cols, 1_000_000);
}

/// An error that sends the user to the format's description names a file this project
/// has (docs/FORMAT.md), not a design file outside it, and the README links to it.
#[test]
fn errors_point_to_the_projects_own_format_description() {
    let no_robot = &EXAMPLE[..EXAMPLE.find("[robot]").unwrap()];
    for source in ["name = \"no workspace\"\n", no_robot] {
        let e = err(source);
        assert!(e.rendered.contains("docs/FORMAT.md"), "{}", e.rendered);
        assert!(!e.rendered.contains("SPEC_FORMAT"), "{}", e.rendered);
    }
    let root = env!("CARGO_MANIFEST_DIR");
    let format = std::fs::read_to_string(format!("{root}/docs/FORMAT.md")).expect("the format");
    assert!(
        format.contains("## Formulas"),
        "the format has its formulas"
    );
    let readme = std::fs::read_to_string(format!("{root}/README.md")).expect("the README");
    assert!(
        readme.contains("](docs/FORMAT.md)"),
        "the README links the format"
    );
}

/// A tab in the map would be one cell shown several columns wide: an error at the tab.
#[test]
fn a_tab_in_the_map_is_an_error_at_its_place() {
    let src = example_with("  \"....\",\n  \"B", "  \"..\t.\",\n  \"B");
    assert!(
        src.contains('\t'),
        "a literal tab, which TOML allows in a string"
    );
    assert_error(
        &src,
        "\t",
        0,
        &[
            "map row 2 has a tab",
            "use `.` or another visible character",
        ],
    );
    // Written as an escape, the tab is still found (the caret then covers the string).
    let src = example_with("  \"....\",\n  \"B", "  \"..\\t.\",\n  \"B");
    assert_error(&src, "\"..\\t.\"", 0, &["map row 2 has a tab"]);
}

/// A character two columns wide, or one that shows as nothing, would not show the map as
/// written (the panel's border would break, or a cell would be blank): an error at it.
#[test]
fn a_wide_or_control_character_in_the_map_is_an_error_at_its_place() {
    let src = example_with("  \"....\",\n  \"B", "  \"..日.\",\n  \"B");
    assert_error(
        &src,
        "日",
        0,
        &["map row 2 has `日`, 2 columns wide", "one column"],
    );
    let src = example_with("  \"....\",\n  \"B", "  \"..\\u0001.\",\n  \"B");
    assert_error(
        &src,
        "\"..\\u0001.\"",
        0,
        &["map row 2 has a control character (U+0001)"],
    );
}

/// A row wider than the first one: the caret stands on its first extra character.
#[test]
fn a_wide_row_is_an_error_at_its_first_extra_character() {
    let src = example_with("\"B...\",\n]", "\"B....\",\n]");
    assert_error(
        &src,
        "\"B....\"",
        5,
        &[
            "map row 4 is 5 characters wide; row 1 is 4",
            "too wide from its character 5",
            "B....\"",
        ],
    );
}

/// Users of LTL tools write `G F goal` or `[]<>goal`; the error says the entry already
/// means that, at the operator's place.
#[test]
fn ltl_operators_get_a_hint() {
    for (written, needle) in [("G F r2", "G F"), ("[]<>r2", "[]<>"), ("GF r2", "GF")] {
        let source = example_with(
            r#"liveness = ["r2"]"#,
            &format!(r#"liveness = ["{written}"]"#),
        );
        let e = assert_error(&source, needle, 0, &["each liveness entry already means"]);
        assert!(e.rendered.contains("postfix `'`"), "{}", e.rendered);
    }
}

/// `epsilon = nan` (or inf) passed every comparison silently; it is an error at the value.
#[test]
fn a_non_finite_epsilon_is_an_error_at_its_value() {
    let source = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/specs/door_unicycle.toml"
    ))
    .unwrap();
    assert!(source.contains("epsilon = 0.4"));
    for bad in ["nan", "inf", "-nan"] {
        let e = err(&source.replace("epsilon = 0.4", &format!("epsilon = {bad}")));
        assert!(
            e.message.contains("`epsilon` must be a finite number"),
            "{bad}: {}",
            e.message
        );
        assert!(
            e.rendered.contains(&format!("epsilon = {bad}")),
            "{}",
            e.rendered
        );
    }
}
