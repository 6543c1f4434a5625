//! `specmend revise FILE`: the paper's Algorithm 1 with the user in the loop. Each round
//! checks the task; when it is unrealizable, extracts the counterstrategy, proposes deadlock
//! revisions (or, without deadlocks, a livelock revision), asks about each proposal exactly
//! as the paper's Section 7 shows, and re-synthesizes with the accepted ones. When every
//! proposal of a round is rejected, the round goes on to its next candidates (the livelock
//! step, then mined assumptions); a rejected proposal is never proposed again. Every
//! sentence it prints comes from the session ([`crate::session::words`], the round's
//! heading); the revised text is the session's ([`Session::written_out`]), written to `-o`,
//! back into the file with `--in-place`, or else beside it as `FILE.revised.EXT`.

use crate::check::DEFAULT_NODE_BUDGET;
use crate::diagnosis::Blame;
use crate::revision::{Proposal, Revision};
use crate::session::{DEFAULT_STATE_BUDGET, Findings, Limits, Round, Session, words};
use serde_json::{Value, json};
use std::io::{BufRead, IsTerminal, Write};
use std::path::{Path, PathBuf};

#[derive(clap::Args, Debug)]
pub struct ReviseArgs {
    /// The task to revise (`.toml`); the embedded paper example when omitted.
    pub file: Option<PathBuf>,
    /// Accept every proposed revision without asking.
    #[arg(long)]
    pub yes: bool,
    /// Print every round as JSON on stdout, with each proposal's decision. Without --yes it
    /// still asks before each revision, on stderr (a terminal is needed, as without --json).
    #[arg(long)]
    pub json: bool,
    /// Write the revised spec here (the input file is never touched without --in-place). An
    /// existing OUT is not replaced without --force; OUT naming FILE itself is --in-place.
    /// Without -o, --in-place or --dry-run it goes beside FILE as FILE.revised.EXT (the
    /// first free FILE.revised-K.EXT when that exists).
    #[arg(short = 'o', long = "output", value_name = "OUT")]
    pub output: Option<PathBuf>,
    /// Run the rounds and say what they find, but write no file.
    #[arg(long, conflicts_with_all = ["output", "in_place"])]
    pub dry_run: bool,
    /// Let -o replace an existing file (never through a symbolic link).
    #[arg(long, requires = "output")]
    pub force: bool,
    /// Write the revised spec back into FILE, keeping its comments and layout; refuses if
    /// FILE changed on disk since it was read.
    #[arg(long, conflicts_with = "output")]
    pub in_place: bool,
    /// Give up after this many rounds of Algorithm 1.
    #[arg(long, default_value_t = 10)]
    pub max_rounds: usize,
    #[arg(long, default_value_t = DEFAULT_NODE_BUDGET)]
    pub node_budget: usize,
    #[arg(long, default_value_t = DEFAULT_STATE_BUDGET)]
    pub state_budget: usize,
    #[command(flatten)]
    pub reading: super::Reading,
    /// When the robot is to blame (no assumption about the environment can help), propose
    /// dropping a guarantee of the unrealizable core: this changes what the robot promises,
    /// so `--yes` accepts it only with this flag.
    #[arg(long)]
    pub weaken: bool,
}

/// How a question is answered.
enum Answers {
    All,
    Ask,
}

/// Exit 0 when the loop ends realizable, 1 when it does not, 2 on error.
pub fn run(args: &ReviseArgs) -> i32 {
    let answers = if args.yes {
        Answers::All
    } else if std::io::stdin().is_terminal() {
        Answers::Ask
    } else {
        eprintln!(
            "specmend revise asks before adding each revision, but there is no terminal to ask on; pass --yes to accept every revision"
        );
        return 2;
    };
    match revise(args, &answers) {
        Ok(code) => code,
        Err(e) => {
            eprintln!("{e}");
            2
        }
    }
}

fn revise(args: &ReviseArgs, answers: &Answers) -> Result<i32, crate::Error> {
    let (original, path, name) = super::source_of(args.file.as_ref())?;
    let limits = Limits::new(args.node_budget, args.state_budget);
    let mut bar = super::progress_bar();
    let mut session = Session::open_as(
        original.clone(),
        path,
        limits,
        args.reading.rule(),
        &mut |done, total| {
            bar(done, total);
        },
    )?;
    let mut rounds: Vec<Value> = Vec::new();
    let mut realizable = false;
    let mut vacuous = false;
    let mut gave_up = false;
    // With --json the prompts go to stderr (stdout is the JSON); with --yes there are none.
    let asking = matches!(answers, Answers::Ask);
    let say = |line: &str| {
        if !args.json {
            outln!("{line}");
        } else if asking {
            eprintln!("{line}");
        }
    };
    // The round number of the last result, and whether its answers changed the accepted set
    // (then the next result is a new round of Algorithm 1).
    let mut last_number = 0;
    let mut accepted_more = false;
    loop {
        if accepted_more && session.rounds() >= args.max_rounds {
            // No further round, but the last answers may have fixed the task: the verdict
            // is the solve's, never assumed.
            let solved = session.solve()?;
            realizable = solved.report.realizable;
            vacuous = solved.report.vacuous;
            gave_up = !realizable;
            break;
        }
        let round = session.round(&|_| {})?;
        let continues = round.number == last_number;
        last_number = round.number;
        let mut record = round_record(&round);
        if continues {
            // The same round of Algorithm 1, after every proposal of it was rejected.
            record["continues_round"] = json!(true);
        }
        if round.report.realizable {
            realizable = true;
            vacuous = round.report.vacuous;
            rounds.push(record);
            break;
        }
        if round.proposals.is_empty() {
            say(round.why_none.as_deref().unwrap_or(words::NONE_FOUND));
            if let Some(d) = &round.diagnosis
                && !args.json
            {
                out!("{}", super::why::render(&name, d, None));
            }
            record["proposals"] = json!([]);
            // Without a start there is no guarantee to weaken: the init lines are at fault.
            let has_start = round.report.initial_positions > 0.0;
            let weakened = match &round.diagnosis {
                Some(d) if d.blame == Some(Blame::Robot) && has_start => {
                    weaken(args, answers, &mut session, d, &mut record, &say)?
                }
                _ => false,
            };
            rounds.push(record);
            if weakened {
                accepted_more = true;
                continue;
            }
            break;
        }
        if let Some(heading) = round.heading {
            say(heading.sentence());
        }
        let mut any = false;
        let mut shown = Vec::new();
        for p in &round.proposals {
            say(&p.explanation);
            if !args.json {
                print_formulas(p, false);
            } else if asking {
                print_formulas(p, true);
            }
            let yes = match answers {
                Answers::All => true,
                Answers::Ask => ask("Accept? (y/n)", args.json)?,
            };
            if yes {
                session.accept(p);
            } else {
                session.reject(p);
            }
            any |= yes;
            let mut v = serde_json::to_value(p).unwrap_or_default();
            // The decision: `false` is a rejection (never proposed again).
            v["accepted"] = Value::Bool(yes);
            shown.push(v);
        }
        record["proposals"] = Value::Array(shown);
        record["round_ms"] = json!(round.round_ms);
        rounds.push(record);
        accepted_more = any;
        if !any {
            say(words::NOTHING_ACCEPTED);
        }
    }
    let already = realizable && rounds.len() == 1;
    if gave_up {
        say(&words::gave_up(args.max_rounds));
    } else if realizable {
        say(words::outcome(realizable, vacuous, already));
    }
    let revised = session.written_out()?;
    if let Some(sentence) = revised.left_out_sentence() {
        say(&sentence);
    }
    let asked_for_a_file = args.output.is_some() || args.in_place;
    // A "revised" copy equal to the input is not a revision, and a weakened task that is
    // still unrealizable is not worth writing: nothing is written.
    let written = if revised.text == original {
        if asked_for_a_file {
            say(words::NOTHING_WRITTEN);
        }
        None
    } else if !session.weakened().is_empty() && !realizable {
        say(words::WEAKENED_STILL_UNREALIZABLE);
        None
    } else if args.dry_run {
        None
    } else {
        Some(write_out(args, &path_of(args), &original, &revised.text)?)
    };
    if let Some(out) = &written {
        say(&words::written_to(out));
    }
    if args.json {
        let doc = json!({
            "file": name,
            "realizable": realizable,
            "vacuous": vacuous,
            "rounds": rounds,
            "written": written.map(|p| p.display().to_string()),
            "left_out": revised.left_out.iter().map(|r| r.formula.clone()).collect::<Vec<_>>(),
        });
        outln!("{}", serde_json::to_string_pretty(&doc).unwrap_or_default());
    }
    Ok(i32::from(!realizable))
}

/// When the robot is to blame: with `--weaken`, proposes dropping a line of the core (asking
/// unless `--yes`) and drops it in the session; without, says how to ask for it. Whether a
/// line was dropped.
fn weaken(
    args: &ReviseArgs,
    answers: &Answers,
    session: &mut Session,
    d: &crate::diagnosis::Diagnosis,
    record: &mut Value,
    say: &dyn Fn(&str),
) -> Result<bool, crate::Error> {
    if !args.weaken {
        say(words::WEAKEN_HINT);
        return Ok(false);
    }
    let Some(weakening) = session.weakening(d)? else {
        say(words::NO_WEAKENING);
        return Ok(false);
    };
    say(&weakening.sentence());
    let yes = match answers {
        Answers::All => true,
        Answers::Ask => ask("Drop it? (y/n)", args.json)?,
    };
    let mut shown = serde_json::to_value(&weakening).unwrap_or_default();
    shown["accepted"] = json!(yes);
    record["weakening"] = shown;
    if yes {
        session.weaken(&weakening);
    }
    Ok(yes)
}

/// A count of positions as JSON: an integer while exact ([`crate::game::count`]).
fn count_json(count: f64) -> Value {
    crate::game::count::serialize(&count, serde_json::value::Serializer).unwrap_or(Value::Null)
}

/// A round as `--json` reports it (its proposals are added by the caller, with the
/// answers).
pub fn round_record(round: &Round) -> Value {
    let mut record = json!({
        "round": round.number,
        "realizable": round.report.realizable,
        "check_ms": round.report.time_ms,
    });
    match &round.findings {
        Findings::Realizable => record["vacuous"] = json!(round.report.vacuous),
        Findings::Counterstrategy {
            states,
            deadlock_states,
        } => {
            record["counterstrategy_states"] = json!(states);
            record["deadlock_states"] = json!(deadlock_states);
        }
        Findings::Zones(stats) => {
            record["deadlock_positions"] = count_json(stats.deadlock_positions);
            record["committed_positions"] = count_json(stats.committed_positions);
            record["input_zones"] = json!(stats.input_zones);
        }
        Findings::OverStateBudget { budget } => {
            record["over_state_budget"] = json!(budget);
        }
        Findings::NoCounterstrategy { why } => record["no_counterstrategy"] = json!(why),
        Findings::OnDemand => record["counterstrategy_on_demand"] = json!(true),
    }
    record["stages_ms"] = round
        .stages_ms
        .iter()
        .map(|(what, ms)| json!([what, ms]))
        .collect();
    if !round.report.realizable {
        record["deadlock_cells"] = json!(round.deadlock_cells);
        record["committed_cells"] = json!(round.committed_cells);
        record["cut_cells"] = json!(round.cut_cells);
        record["rejected_not_proposed"] = json!(round.refused);
        record["unhelpful_not_proposed"] = json!(round.unhelpful);
        if let Some(heading) = round.heading {
            record["heading"] = json!(heading.sentence());
        }
        if let Some(why) = &round.why_none {
            record["why_none"] = json!(why);
        }
        if let Some(d) = &round.diagnosis {
            record["diagnosis"] = serde_json::to_value(d).unwrap_or_default();
        }
    }
    record
}

/// A proposal's formulas, one a line, under its sentence (on stderr with `--json`, whose
/// stdout is the JSON).
fn print_formulas(p: &Proposal, to_stderr: bool) {
    for r in &p.revisions {
        let line = match r.kind {
            // The robot's own guarantee, in its own words.
            crate::revision::RevisionKind::SysSafety => format!(
                "    {:<15} {:<34} {}",
                section_name(r),
                r.formula,
                r.comment.lines().next().unwrap_or_default()
            ),
            _ => format!("    {:<15} {}", section_name(r), r.formula),
        };
        if to_stderr {
            eprintln!("{line}");
        } else {
            outln!("{line}");
        }
    }
}

fn section_name(r: &Revision) -> String {
    let (table, key) = r.kind.section();
    format!("[{table}] {key}")
}

/// Prints the question (on stderr when stdout is JSON) and reads `y`/`n` from the terminal.
fn ask(question: &str, to_stderr: bool) -> Result<bool, crate::Error> {
    let stdin = std::io::stdin();
    loop {
        if to_stderr {
            eprintln!("{question}");
        } else {
            outln!("{question}");
            let _ = std::io::stdout().flush();
        }
        let mut line = String::new();
        let n = stdin
            .lock()
            .read_line(&mut line)
            .map_err(|source| crate::Error::Io {
                path: "<stdin>".into(),
                source,
            })?;
        if n == 0 {
            return Ok(false);
        }
        match line.trim() {
            "y" | "Y" | "yes" => return Ok(true),
            "n" | "N" | "no" => return Ok(false),
            _ => {}
        }
    }
}

/// The file revise reads: FILE, or the embedded example's name in the current folder.
fn path_of(args: &ReviseArgs) -> PathBuf {
    args.file
        .clone()
        .unwrap_or_else(|| PathBuf::from("paper_example1.toml"))
}

/// Writes the revised text to `-o OUT`, with `--in-place` back to the input file if it
/// still holds what was read, or else to a new file beside `input`
/// ([`crate::save::free_revised_path`]: `FILE.revised.EXT`, never replacing a file). Each
/// write is [`crate::save`]'s: temporary file, sync, rename; never through a symbolic link.
/// `-o` naming the input itself is `--in-place`; an existing OUT is replaced only with
/// `--force`. Where it was written.
fn write_out(
    args: &ReviseArgs,
    input: &Path,
    original: &str,
    text: &str,
) -> Result<PathBuf, crate::Error> {
    use crate::save::{Expect, save};
    let failed = |path: &Path, e: crate::save::SaveError| crate::Error::Io {
        path: path.display().to_string(),
        source: std::io::Error::other(e.with_force_hint()),
    };
    let same_file = |a: &Path, b: &Path| match (a.canonicalize(), b.canonicalize()) {
        (Ok(a), Ok(b)) => a == b,
        _ => false,
    };
    if let Some(out) = &args.output {
        let expect = match &args.file {
            Some(file) if same_file(out, file) => Expect::Holding(original),
            _ if args.force => Expect::Anything,
            _ => Expect::Absent,
        };
        save(out, text, expect).map_err(|e| failed(out, e))?;
        return Ok(out.clone());
    }
    if args.in_place {
        let Some(file) = &args.file else {
            return Err(crate::Error::Io {
                path: "<embedded>".into(),
                source: std::io::Error::other(
                    "--in-place needs a FILE (the embedded example cannot be written)",
                ),
            });
        };
        save(file, text, Expect::Holding(original)).map_err(|e| failed(file, e))?;
        return Ok(file.clone());
    }
    let out = crate::save::free_revised_path(input);
    save(&out, text, Expect::Absent).map_err(|e| failed(&out, e))?;
    Ok(out)
}
