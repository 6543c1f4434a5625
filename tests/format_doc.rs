//! docs/FORMAT.md against the reader: every key the reader knows is documented there, and
//! every example there is read as the page says.

use std::path::Path;

use specmend::spec;

const FORMAT: &str = include_str!("../docs/FORMAT.md");
const EXAMPLE: &str = include_str!("../specs/paper_example1.toml");
const UNICYCLE: &str = include_str!("../specs/door_unicycle.toml");
const DOUBLE_INTEGRATOR: &str = include_str!("../specs/door_double_integrator.toml");

/// The keys a table accepts, as the reader lists them when it meets an unknown one: `text`
/// with `zzz_unknown = 1` added right after `header` (the line that opens the table, or ""
/// for the top level).
fn known_keys(text: &str, header: &str) -> Vec<String> {
    let source = if header.is_empty() {
        format!("zzz_unknown = 1\n{text}")
    } else {
        assert!(text.contains(header), "{header} not in the spec");
        text.replacen(header, &format!("{header}\nzzz_unknown = 1"), 1)
    };
    let e = match spec::parse(&source, Path::new("t.toml")) {
        Ok(_) => panic!("an unknown key under {header:?} was accepted"),
        Err(e) => e,
    };
    assert!(e.message.contains("zzz_unknown"), "{}", e.rendered);
    let list = e
        .rendered
        .lines()
        .find_map(|l| l.split_once("expected one of: ").map(|(_, keys)| keys))
        .unwrap_or_else(|| panic!("no key list in:\n{}", e.rendered));
    list.split(", ").map(str::to_string).collect()
}

#[test]
fn every_key_the_reader_knows_is_documented() {
    let tables = [
        (EXAMPLE, "", "the top level"),
        (EXAMPLE, "[workspace]", "[workspace]"),
        (EXAMPLE, "[robot]", "[robot] of a grid"),
        (UNICYCLE, "[robot]", "[robot] of a unicycle"),
        (
            DOUBLE_INTEGRATOR,
            "[robot]",
            "[robot] of a double integrator",
        ),
        (EXAMPLE, "[env]", "[env]"),
        (EXAMPLE, "[sys]", "[sys]"),
    ];
    let mut seen = 0;
    for (text, header, what) in tables {
        for key in known_keys(text, header) {
            seen += 1;
            assert!(
                FORMAT.contains(&format!("| `{key}` |")),
                "{what} accepts `{key}`, which docs/FORMAT.md has no table row for"
            );
        }
    }
    assert!(seen >= 25, "only {seen} keys found: the probe is broken");
}

/// The ```toml blocks of the page: whole tasks must be read without error; a `[robot]`
/// block must be read in place of the paper example's `[robot]`.
#[test]
fn the_examples_of_the_format_are_read() {
    let blocks: Vec<&str> = FORMAT
        .split("```toml\n")
        .skip(1)
        .map(|rest| &rest[..rest.find("```").expect("a closed block")])
        .collect();
    assert!(blocks.len() >= 5, "{} toml blocks", blocks.len());
    let (before_robot, rest) = EXAMPLE.split_at(EXAMPLE.find("[robot]").unwrap());
    let after_robot = &rest[rest.find("[env]").unwrap()..];
    let mut read = 0;
    for block in blocks {
        let source = if block.contains("[workspace]") {
            block.to_string()
        } else if block.starts_with("[robot]") {
            format!("{before_robot}{block}\n{after_robot}")
        } else {
            continue;
        };
        if let Err(e) = spec::parse(&source, Path::new("docs/FORMAT.md")) {
            panic!(
                "a docs/FORMAT.md example is not read:\n{}\n{source}",
                e.rendered
            );
        }
        read += 1;
    }
    assert!(read >= 4, "only {read} examples were checked");
}
