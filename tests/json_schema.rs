//! Every `--json` output of the real binary against its JSON Schema in `docs/`: `check`,
//! `trace` and `why` on every spec of `specs/`, `revise --yes --json` on each of them (and on
//! tasks that reach the rounds' other shapes), `simulate --json` on the continuous tasks.
//!
//! The schemas are draft 2020-12. The validator here is small and checks the keywords the
//! schemas use: `type`, `enum`, `const`, `properties`, `required`, `additionalProperties`,
//! `items`, `prefixItems`, `minItems`, `maxItems`, `minimum`, `exclusiveMinimum`, `anyOf` and
//! `$ref` (within a file, or to a sibling file). A schema that uses any other keyword fails
//! the lint below, so no constraint written in a schema goes unchecked. One deliberate
//! strictness beyond the standard: a count must be written as an integer (`32`, not `32.0`,
//! which the standard would accept) unless it is past 2^53, where it is written in exponent
//! form; `--json` promises integers.

mod external;

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::Command;

use serde_json::{Value, json};

const SCHEMAS: [&str; 5] = [
    "check.schema.json",
    "trace.schema.json",
    "why.schema.json",
    "revise.schema.json",
    "simulate.schema.json",
];

/// Keywords that only annotate (never constrain).
const ANNOTATIONS: [&str; 5] = ["$schema", "$id", "title", "description", "$defs"];

/// Keywords the validator checks.
const CHECKED: [&str; 14] = [
    "$ref",
    "type",
    "enum",
    "const",
    "properties",
    "required",
    "additionalProperties",
    "items",
    "prefixItems",
    "minItems",
    "maxItems",
    "minimum",
    "exclusiveMinimum",
    "anyOf",
];

/// The schema files, by file name.
struct Schemas {
    files: BTreeMap<String, Value>,
}

impl Schemas {
    fn load() -> Schemas {
        let docs = Path::new(env!("CARGO_MANIFEST_DIR")).join("docs");
        let files = SCHEMAS
            .iter()
            .map(|name| {
                let text = std::fs::read_to_string(docs.join(name))
                    .unwrap_or_else(|e| panic!("docs/{name}: {e}"));
                let schema: Value = serde_json::from_str(&text)
                    .unwrap_or_else(|e| panic!("docs/{name} is not JSON: {e}"));
                ((*name).to_string(), schema)
            })
            .collect();
        Schemas { files }
    }

    /// The problems of `doc` against the schema file `name`; empty when it conforms.
    fn errors(&self, name: &str, doc: &Value) -> Vec<String> {
        let mut errors = Vec::new();
        self.validate(name, &self.files[name], doc, "", &mut errors);
        errors
    }

    /// `$ref` from the file `base`: `#/pointer`, `file.json` or `file.json#/pointer`.
    fn resolve<'s>(&'s self, base: &str, reference: &str) -> (String, &'s Value) {
        let (file, pointer) = reference.split_once('#').unwrap_or((reference, ""));
        let file = if file.is_empty() { base } else { file };
        let root = self
            .files
            .get(file)
            .unwrap_or_else(|| panic!("$ref {reference:?} names an unknown file"));
        let target = root
            .pointer(pointer)
            .unwrap_or_else(|| panic!("$ref {reference:?} points at nothing"));
        (file.to_string(), target)
    }

    fn validate(&self, base: &str, schema: &Value, v: &Value, at: &str, errors: &mut Vec<String>) {
        let Some(schema) = schema.as_object() else {
            panic!("a schema at {at:?} in {base} is not an object");
        };
        let mut fail = |what: String| errors.push(format!("{}: {what}", shown(at)));
        if let Some(types) = schema.get("type") {
            let types: Vec<&str> = match types {
                Value::String(t) => vec![t.as_str()],
                Value::Array(ts) => ts.iter().filter_map(Value::as_str).collect(),
                _ => panic!("`type` must be a string or an array"),
            };
            if !types.iter().any(|t| has_type(v, t)) {
                fail(format!("{} is not of type {types:?}", brief(v)));
            }
        }
        if let Some(Value::Array(values)) = schema.get("enum")
            && !values.contains(v)
        {
            fail(format!("{} is not one of {values:?}", brief(v)));
        }
        if let Some(c) = schema.get("const")
            && c != v
        {
            fail(format!("{} is not {c}", brief(v)));
        }
        if let Some(n) = v.as_f64() {
            if let Some(min) = schema.get("minimum").and_then(Value::as_f64)
                && n < min
            {
                fail(format!("{n} is below the minimum {min}"));
            }
            if let Some(min) = schema.get("exclusiveMinimum").and_then(Value::as_f64)
                && n <= min
            {
                fail(format!("{n} is not above {min}"));
            }
        }
        if let Some(object) = v.as_object() {
            let properties = schema.get("properties").and_then(Value::as_object);
            if let Some(Value::Array(required)) = schema.get("required") {
                for key in required.iter().filter_map(Value::as_str) {
                    if !object.contains_key(key) {
                        fail(format!("the required key `{key}` is missing"));
                    }
                }
            }
            for (key, value) in object {
                let inner = format!("{at}/{key}");
                match properties.and_then(|p| p.get(key)) {
                    Some(s) => self.validate(base, s, value, &inner, errors),
                    None => match schema.get("additionalProperties") {
                        Some(Value::Bool(false)) => {
                            errors.push(format!(
                                "{}: the key `{key}` is not in the schema",
                                shown(at)
                            ));
                        }
                        Some(s @ Value::Object(_)) => self.validate(base, s, value, &inner, errors),
                        _ => {}
                    },
                }
            }
        }
        if let Some(items) = v.as_array() {
            let prefix = schema
                .get("prefixItems")
                .and_then(Value::as_array)
                .map_or(&[][..], Vec::as_slice);
            let mut fail = |what: String| errors.push(format!("{}: {what}", shown(at)));
            if let Some(min) = schema.get("minItems").and_then(Value::as_u64)
                && (items.len() as u64) < min
            {
                fail(format!("{} items, fewer than {min}", items.len()));
            }
            if let Some(max) = schema.get("maxItems").and_then(Value::as_u64)
                && (items.len() as u64) > max
            {
                fail(format!("{} items, more than {max}", items.len()));
            }
            for (k, item) in items.iter().enumerate() {
                let inner = format!("{at}/{k}");
                match (prefix.get(k), schema.get("items")) {
                    (Some(s), _) | (None, Some(s)) => self.validate(base, s, item, &inner, errors),
                    (None, None) => {}
                }
            }
        }
        if let Some(Value::Array(branches)) = schema.get("anyOf") {
            let all: Vec<Vec<String>> = branches
                .iter()
                .map(|b| {
                    let mut e = Vec::new();
                    self.validate(base, b, v, at, &mut e);
                    e
                })
                .collect();
            if all.iter().all(|e| !e.is_empty()) {
                errors.push(format!(
                    "{}: matches none of anyOf: {}",
                    shown(at),
                    all.iter()
                        .map(|e| e.join("; "))
                        .collect::<Vec<_>>()
                        .join(" | ")
                ));
            }
        }
        if let Some(Value::String(reference)) = schema.get("$ref") {
            let (file, target) = self.resolve(base, reference);
            self.validate(&file, target, v, at, errors);
        }
    }

    /// Panics on a keyword the validator does not check, and on an object schema that does
    /// not say whether other keys are allowed; returns how many schemas it saw.
    fn lint(&self) -> usize {
        let mut seen = 0;
        for (name, schema) in &self.files {
            lint(name, schema, "", &mut seen);
        }
        seen
    }
}

fn lint(file: &str, schema: &Value, at: &str, seen: &mut usize) {
    let Some(object) = schema.as_object() else {
        panic!("{file}{at}: a schema must be an object");
    };
    *seen += 1;
    for (key, value) in object {
        assert!(
            ANNOTATIONS.contains(&key.as_str()) || CHECKED.contains(&key.as_str()),
            "{file}{at}: `{key}` is not a keyword the validator checks"
        );
        let inner = format!("{at}/{key}");
        match key.as_str() {
            "properties" | "$defs" => {
                for (name, s) in value.as_object().expect("a map of schemas") {
                    lint(file, s, &format!("{inner}/{name}"), seen);
                }
            }
            "items" | "additionalProperties" if value.is_object() => {
                lint(file, value, &inner, seen);
            }
            "prefixItems" | "anyOf" => {
                for (k, s) in value
                    .as_array()
                    .expect("a list of schemas")
                    .iter()
                    .enumerate()
                {
                    lint(file, s, &format!("{inner}/{k}"), seen);
                }
            }
            _ => {}
        }
    }
    let is_object = object.get("type").is_some_and(|t| match t {
        Value::String(t) => t == "object",
        Value::Array(ts) => ts.iter().any(|t| t == "object"),
        _ => false,
    });
    if is_object {
        assert!(
            object.contains_key("additionalProperties"),
            "{file}{at}: an object schema must close (or type) its other keys"
        );
        assert!(
            object.contains_key("required"),
            "{file}{at}: an object schema must list its required keys"
        );
    }
}

/// JSON Schema's types; `integer` is stricter than the standard (see the file's comment).
fn has_type(v: &Value, t: &str) -> bool {
    match t {
        "null" => v.is_null(),
        "boolean" => v.is_boolean(),
        "object" => v.is_object(),
        "array" => v.is_array(),
        "string" => v.is_string(),
        "number" => v.is_number(),
        "integer" => {
            v.is_u64()
                || v.is_i64()
                || v.as_f64()
                    .is_some_and(|x| x.fract() == 0.0 && x.abs() >= 9_007_199_254_740_992.0)
        }
        other => panic!("unknown type {other:?}"),
    }
}

fn shown(at: &str) -> &str {
    if at.is_empty() { "the document" } else { at }
}

fn brief(v: &Value) -> String {
    let text = v.to_string();
    match text.char_indices().nth(60) {
        Some((cut, _)) => format!("{}…", &text[..cut]),
        None => text,
    }
}

// ---------------------------------------------------------------------------------------
// The validator itself.

#[test]
fn the_validator_rejects_what_a_schema_forbids() {
    let schema = json!({
        "type": "object",
        "properties": {
            "n": { "type": "integer", "minimum": 0 },
            "t": { "type": "number", "exclusiveMinimum": 0 },
            "kind": { "enum": ["a", "b"] },
            "fixed": { "const": true },
            "pair": {
                "type": "array",
                "prefixItems": [{ "type": "string" }, { "type": "boolean" }],
                "minItems": 2,
                "maxItems": 2
            },
            "names": { "type": "array", "items": { "type": "string" } },
            "either": { "anyOf": [{ "type": "null" }, { "$ref": "#/$defs/inner" }] }
        },
        "required": ["n", "kind"],
        "additionalProperties": false,
        "$defs": {
            "inner": {
                "type": "object",
                "properties": { "x": { "type": "string" } },
                "required": ["x"],
                "additionalProperties": false
            }
        }
    });
    let schemas = Schemas {
        files: BTreeMap::from([("t.json".to_string(), schema)]),
    };
    assert_eq!(
        schemas.lint(),
        15,
        "every schema of the document, nested ones too"
    );
    let good = json!({
        "n": 3, "t": 0.5, "kind": "a", "fixed": true, "pair": ["x", false],
        "names": ["p", "q"], "either": { "x": "y" }
    });
    assert_eq!(schemas.errors("t.json", &good), Vec::<String>::new());
    assert!(
        schemas
            .errors("t.json", &json!({"n": 0, "kind": "b", "either": null}))
            .is_empty()
    );
    // Exponent form past 2^53 is an integer, as the README says counts may be written.
    assert!(
        schemas
            .errors("t.json", &json!({"n": 1e20, "kind": "a"}))
            .is_empty()
    );

    let bad = [
        (json!({"kind": "a"}), "the required key `n` is missing"),
        (json!({"n": 32.0, "kind": "a"}), "is not of type"),
        (json!({"n": "3", "kind": "a"}), "is not of type"),
        (json!({"n": -1, "kind": "a"}), "below the minimum"),
        (json!({"n": 1, "t": 0, "kind": "a"}), "is not above"),
        (json!({"n": 1, "kind": "c"}), "is not one of"),
        (json!({"n": 1, "kind": "a", "fixed": false}), "is not true"),
        (
            json!({"n": 1, "kind": "a", "extra": 1}),
            "the key `extra` is not in the schema",
        ),
        (json!({"n": 1, "kind": "a", "pair": ["x"]}), "fewer than 2"),
        (
            json!({"n": 1, "kind": "a", "pair": ["x", true, 1]}),
            "more than 2",
        ),
        (json!({"n": 1, "kind": "a", "pair": [true, "x"]}), "/pair/0"),
        (json!({"n": 1, "kind": "a", "names": ["p", 7]}), "/names/1"),
        (
            json!({"n": 1, "kind": "a", "either": {"x": 1}}),
            "matches none of anyOf",
        ),
        (
            json!({"n": 1, "kind": "a", "either": {}}),
            "the required key `x` is missing",
        ),
        (json!([1]), "is not of type"),
    ];
    for (doc, why) in bad {
        let errors = schemas.errors("t.json", &doc);
        assert!(
            errors.iter().any(|e| e.contains(why)),
            "{doc} should fail with {why:?}, got {errors:?}"
        );
    }
}

#[test]
fn the_schemas_use_only_what_the_validator_checks() {
    let schemas = Schemas::load();
    assert!(schemas.lint() > 60, "the schemas are this small?");
    let unchecked = Schemas {
        files: BTreeMap::from([(
            "u.json".to_string(),
            json!({"type": "object", "properties": {}, "required": [], "additionalProperties": false, "pattern": "x"}),
        )]),
    };
    assert!(std::panic::catch_unwind(|| unchecked.lint()).is_err());
    let open = Schemas {
        files: BTreeMap::from([(
            "o.json".to_string(),
            json!({"type": "object", "properties": {}, "required": []}),
        )]),
    };
    assert!(std::panic::catch_unwind(|| open.lint()).is_err());
}

/// Real documents, changed the ways a careless change to the code would change them.
#[test]
fn the_schemas_reject_wrong_documents() {
    let schemas = Schemas::load();
    let (check, _) = run_json(&["check", "--json", "specs/paper_example1.toml"], &[1]);
    assert!(schemas.errors("check.schema.json", &check).is_empty());
    let (trace, _) = run_json(&["trace", "--json", "specs/paper_example1.toml"], &[1]);
    let (why, _) = run_json(&["why", "--json", "specs/paper_example1.toml"], &[1]);
    let dir = temp("wrong");
    let out = dir.join("r.toml");
    let (revise, _) = run_json(
        &[
            "revise",
            "--yes",
            "--json",
            "specs/paper_example1.toml",
            "-o",
            out.to_str().unwrap(),
        ],
        &[0],
    );
    let wrong: [(&str, &Value, &str, Value); 10] = [
        (
            "check.schema.json",
            &check,
            "/initial_positions",
            json!(32.0),
        ),
        ("check.schema.json", &check, "/verdict", json!("maybe")),
        ("check.schema.json", &check, "/warnings", json!("none")),
        (
            "trace.schema.json",
            &trace,
            "/steps/0/inputs/0",
            json!(["sen"]),
        ),
        (
            "trace.schema.json",
            &trace,
            "/ending/kind",
            json!("stalemate"),
        ),
        ("why.schema.json", &why, "/core/0/line", json!(0)),
        ("why.schema.json", &why, "/starts/total", json!(32.5)),
        (
            "revise.schema.json",
            &revise,
            "/rounds/0/proposals/0/accepted",
            json!("yes"),
        ),
        (
            "revise.schema.json",
            &revise,
            "/rounds/0/proposals/0/revisions/0/kind",
            json!("sys_liveness"),
        ),
        ("revise.schema.json", &revise, "/rounds/0/round", json!(0)),
    ];
    for (schema, doc, pointer, value) in wrong {
        let mut changed = doc.clone();
        *changed
            .pointer_mut(pointer)
            .unwrap_or_else(|| panic!("{schema}: no {pointer} in {doc}")) = value.clone();
        assert!(
            !schemas.errors(schema, &changed).is_empty(),
            "{schema} accepts {pointer} = {value}"
        );
    }
    // A missing key and an unknown one.
    let mut missing = check.clone();
    missing.as_object_mut().unwrap().remove("verdict");
    assert!(!schemas.errors("check.schema.json", &missing).is_empty());
    let mut extra = revise.clone();
    extra
        .as_object_mut()
        .unwrap()
        .insert("extra".into(), json!(1));
    assert!(!schemas.errors("revise.schema.json", &extra).is_empty());
    let mut round = revise.clone();
    round["rounds"][0]
        .as_object_mut()
        .unwrap()
        .remove("proposals");
    assert!(
        !schemas.errors("revise.schema.json", &round).is_empty(),
        "an unrealizable round without proposals"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

// ---------------------------------------------------------------------------------------
// The real outputs.

fn specs() -> Vec<String> {
    let mut specs: Vec<String> =
        std::fs::read_dir(Path::new(env!("CARGO_MANIFEST_DIR")).join("specs"))
            .unwrap()
            .map(|e| e.unwrap().path())
            .filter(|p| p.extension().is_some_and(|e| e == "toml"))
            .map(|p| format!("specs/{}", p.file_name().unwrap().to_string_lossy()))
            .collect();
    specs.sort();
    assert!(specs.len() >= 7, "{specs:?}");
    specs
}

fn temp(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("specmend-schema-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// Runs the binary from the project folder; its stdout as JSON and its exit code, which must
/// be one of `codes`.
fn run_json(args: &[&str], codes: &[i32]) -> (Value, i32) {
    let out = Command::new(env!("CARGO_BIN_EXE_specmend"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("run specmend");
    let code = out.status.code().unwrap_or(-1);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(codes.contains(&code), "{args:?} exited {code}: {stderr}");
    let doc = serde_json::from_slice(&out.stdout).unwrap_or_else(|e| {
        panic!(
            "{args:?}: stdout is not JSON ({e}):\n{}\n{stderr}",
            String::from_utf8_lossy(&out.stdout)
        )
    });
    (doc, code)
}

/// Validates and returns the document; the exit code must agree with `realizable`.
fn conforming(schemas: &Schemas, schema: &str, args: &[&str], codes: &[i32]) -> Value {
    let (doc, code) = run_json(args, codes);
    let errors = schemas.errors(schema, &doc);
    assert!(
        errors.is_empty(),
        "{args:?} against docs/{schema}:\n{}",
        errors.join("\n")
    );
    if let Some(realizable) = doc.get("realizable").and_then(Value::as_bool) {
        assert_eq!(
            code,
            i32::from(!realizable),
            "{args:?}: exit code and `realizable`"
        );
    }
    doc
}

/// A copy of the paper example whose init sections no position satisfies, and one whose
/// robot is to blame (a goal `false`), for the shapes the specs do not reach.
fn odd_tasks(dir: &Path) -> Vec<PathBuf> {
    let example = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("specs/paper_example1.toml"),
    )
    .unwrap();
    let no_start = example.replace("[sys]\n", "[sys]\ninit = [\"r2\", \"x1\"]\n");
    let robot = example.replace("liveness = [\"r2\"]", "liveness = [\"r2\", \"false\"]");
    assert!(
        no_start != example && robot != example,
        "the paper example changed"
    );
    let mut out = Vec::new();
    for (name, text) in [("no_start.toml", no_start), ("robot_to_blame.toml", robot)] {
        let path = dir.join(name);
        std::fs::write(&path, text).unwrap();
        out.push(path);
    }
    out
}

#[test]
fn check_json_matches_its_schema_on_every_spec() {
    let schemas = Schemas::load();
    let dir = temp("check");
    let mut verdicts = Vec::new();
    let mut files: Vec<String> = specs();
    files.extend(odd_tasks(&dir).iter().map(|p| p.display().to_string()));
    for spec in &files {
        let doc = conforming(
            &schemas,
            "check.schema.json",
            &["check", "--json", spec],
            &[0, 1],
        );
        verdicts.push(doc["verdict"].as_str().unwrap().to_string());
    }
    // Realizable and unrealizable specs, continuous ones (with their abstraction) and a
    // task without a start are all among them.
    for verdict in ["realizable", "unrealizable", "no_initial_position"] {
        assert!(
            verdicts.iter().any(|v| v == verdict),
            "no {verdict} in {verdicts:?}"
        );
    }
    // The paper authors' motion file, where their tool's verdict is reported.
    let paper = external::path("paper-code").join("four_regions_with_coarse_abstraction");
    if !external::absent("paper-code") {
        let doc = conforming(
            &schemas,
            "check.schema.json",
            &[
                "check",
                "--json",
                "--abstraction",
                paper.join("coarseTestAbstraction.bdd").to_str().unwrap(),
                paper.join("four_regions.slugsin").to_str().unwrap(),
            ],
            &[0, 1],
        );
        assert!(doc["paper_code_verdict"].is_boolean());
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn trace_json_matches_its_schema_on_every_spec() {
    let schemas = Schemas::load();
    let dir = temp("trace");
    let mut files: Vec<String> = specs();
    files.extend(odd_tasks(&dir).iter().map(|p| p.display().to_string()));
    let mut endings = Vec::new();
    for spec in &files {
        let (doc, code) = run_json(&["trace", "--json", spec], &[0, 1]);
        let errors = schemas.errors("trace.schema.json", &doc);
        assert!(errors.is_empty(), "trace {spec}:\n{}", errors.join("\n"));
        assert_eq!(
            code,
            i32::from(doc["verdict"] != "realizable"),
            "trace {spec}"
        );
        endings.push(doc["ending"]["kind"].as_str().unwrap_or("none").to_string());
    }
    assert!(endings.iter().any(|e| e == "deadlock"), "{endings:?}");
    assert!(endings.iter().any(|e| e == "none"), "{endings:?}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn why_json_matches_its_schema_on_every_spec() {
    let schemas = Schemas::load();
    let dir = temp("why");
    let mut files: Vec<String> = specs();
    files.extend(odd_tasks(&dir).iter().map(|p| p.display().to_string()));
    for spec in &files {
        conforming(
            &schemas,
            "why.schema.json",
            &["why", "--json", spec],
            &[0, 1],
        );
    }
    // --all and --analyze add cores and slugs' analyses (grid tasks: quick).
    for spec in ["specs/paper_example1.toml", "specs/patrol_grid.toml"] {
        let doc = conforming(
            &schemas,
            "why.schema.json",
            &["why", "--json", "--all", "--analyze", spec],
            &[0, 1],
        );
        assert!(doc["analyses"]["interaction"].is_array(), "{spec}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// `revise --yes --json` on every spec (written with `-o` into a temporary folder), then
/// `simulate --json` on each continuous task that ends realizable, as written or revised.
/// `revise --json` without `--yes` is refused (there is no terminal to ask on): exit 2 and
/// nothing on stdout, so the schema describes every `--json` revise prints.
#[test]
fn revise_and_simulate_json_match_their_schemas_on_every_spec() {
    let schemas = Schemas::load();
    let dir = temp("revise");
    let mut files: Vec<String> = specs();
    files.extend(odd_tasks(&dir).iter().map(|p| p.display().to_string()));
    let mut simulated = 0;
    for (k, spec) in files.iter().enumerate() {
        let out = dir.join(format!("revised-{k}.toml"));
        let doc = conforming(
            &schemas,
            "revise.schema.json",
            &[
                "revise",
                "--yes",
                "--weaken",
                "--json",
                spec,
                "-o",
                out.to_str().unwrap(),
            ],
            &[0, 1],
        );
        assert_eq!(doc["written"].is_string(), out.exists(), "revise {spec}");
        let text = std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join(spec))
            .or_else(|_| std::fs::read_to_string(spec))
            .unwrap();
        let continuous =
            text.contains("model = \"unicycle\"") || text.contains("model = \"double-integrator\"");
        if continuous && doc["realizable"] == true {
            let task = if out.exists() {
                out.display().to_string()
            } else {
                spec.clone()
            };
            conforming(
                &schemas,
                "simulate.schema.json",
                &["simulate", "--json", "--steps", "40", "--seed", "1", &task],
                &[0],
            );
            simulated += 1;
        }
    }
    assert!(simulated >= 2, "only {simulated} simulations");
    let refused = Command::new(env!("CARGO_BIN_EXE_specmend"))
        .args(["revise", "--json", "specs/paper_example1.toml"])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .unwrap();
    assert_eq!(refused.status.code(), Some(2));
    assert!(refused.stdout.is_empty());
    let _ = std::fs::remove_dir_all(&dir);
}
