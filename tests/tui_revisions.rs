//! The revisions list as a person reviewing proposals needs it: `x` rejects the
//! selected proposal and the list shows accepted, rejected and open entries apart without
//! colour; after an accept the selection moves to the new round's first open proposal; the
//! round counter counts results of a new accepted set, not toggles or cancels.

use specmend::tui::app::{App, Effect, Key};

mod tui_common;
use tui_common::{frame, text};

/// Example tasks open in the dark theme; a key's re-synthesis runs at once.
fn opened(name: &str) -> App {
    tui_common::opened(name, "dark")
}

fn press(app: &mut App, key: Key) -> Effect {
    tui_common::press_settled(app, key)
}

/// factory_grid: `x` on station_1's revision rejects it (the list says so in words, below
/// the open one, which is now selected); `space` accepts station_2's; the next round does
/// not offer station_1's revision again as open; `x` on the rejected entry takes it back.
#[test]
fn x_rejects_the_selected_proposal_and_the_list_shows_each_decision() {
    let mut app = opened("factory_grid.toml");
    let entries = app.entries();
    assert_eq!(entries.len(), 2);
    assert!(entries.iter().all(|e| e.open()));
    let station_1 = entries[0].proposal.clone();
    assert!(station_1.explanation.contains("station_1"));
    assert_eq!(
        press(&mut app, Key::Char('x')),
        Effect::None,
        "one is still open"
    );
    let entries = app.entries();
    assert!(entries[0].open() && entries[1].rejected);
    assert_eq!(entries[1].proposal, station_1);
    let shown = text(&frame(&app, 120, 36));
    assert!(
        shown.contains("[-] deadlock, rejected: When within 0.5 m of station_1"),
        "{shown}"
    );
    assert!(
        shown.contains("[ ] deadlock: When within 0.5 m of station_2"),
        "{shown}"
    );
    assert_eq!(app.selected, 0, "the open one takes its place");

    assert_eq!(press(&mut app, Key::Char(' ')), Effect::Synthesize);
    let entries = app.entries();
    assert!(entries[0].accepted);
    let again: Vec<_> = entries
        .iter()
        .filter(|e| e.proposal.revisions == station_1.revisions)
        .collect();
    assert_eq!(again.len(), 1, "station_1's revision is listed once");
    assert!(again[0].rejected, "and as rejected, not open");
    // Nothing else helps while station_1's deadlock stays: the why view opens; esc shows
    // the list again.
    if app.why_shown().is_some() {
        press(&mut app, Key::Esc);
    }
    let shown = text(&frame(&app, 120, 36));
    assert!(
        shown.contains("[x] deadlock: When within 0.5 m of station_2"),
        "{shown}"
    );
    assert!(shown.contains("[-] deadlock, rejected: When within 0.5 m of station_1"));

    // `x` on a rejected entry takes the rejection back.
    let at = app.entries().iter().position(|e| e.rejected).unwrap();
    while app.selected < at {
        press(&mut app, Key::Down);
    }
    press(&mut app, Key::Char('x'));
    assert!(app.rejected.is_empty());
    // The help lists the key.
    press(&mut app, Key::Char('?'));
    let help = text(&frame(&app, 120, 40));
    assert!(help.contains("reject the selected revision"), "{help}");
}

/// Rejecting the last open proposal of a round asks for the round's next candidates. In
/// Example 1 the paper's livelock step has none that changes the game while the deadlock
/// stays (each would leave the environment its deadlock), and no mined assumption helps: the
/// why view says so, and the deadlock revision is listed once, as rejected.
#[test]
fn rejecting_the_last_open_proposal_resynthesizes() {
    let mut app = opened("paper_example1.toml");
    assert_eq!(app.entries().len(), 1);
    let rejected = app.entries()[0].proposal.clone();
    assert_eq!(press(&mut app, Key::Char('x')), Effect::Synthesize);
    assert_eq!(app.round(), 1, "a rejection is not a new round");
    let entries = app.entries();
    assert!(!entries.iter().any(|e| e.open()), "nothing helps");
    let shown: Vec<_> = entries.iter().filter(|e| e.proposal == rejected).collect();
    assert_eq!(shown.len(), 1);
    assert!(shown[0].rejected);
    let why = app
        .why_shown()
        .expect("the why view says why nothing is proposed");
    assert_eq!(
        why.0.diagnosis.blame,
        Some(specmend::diagnosis::Blame::Environment)
    );
    let frame_text = text(&frame(&app, 120, 36));
    assert!(
        frame_text.contains("was rejected or would not change the game"),
        "{frame_text}"
    );
}

/// Example 1: accepting the deadlock revision selects the livelock revision of round 2.
#[test]
fn after_an_accept_the_selection_moves_to_the_first_open_proposal() {
    let mut app = opened("paper_example1.toml");
    assert_eq!(press(&mut app, Key::Char(' ')), Effect::Synthesize);
    let entries = app.entries();
    assert!(entries[0].accepted);
    let open = entries
        .iter()
        .position(|e| e.open())
        .expect("round 2 proposes");
    assert_eq!(app.selected, open);
    assert_eq!(app.round(), 2);
}

/// "round N" counts results with a new accepted set: not the toggle itself, not a toggle
/// whose job was cancelled, not a re-synthesis of the same set.
#[test]
fn the_round_counts_results_of_algorithm_1_not_toggles_or_cancels() {
    let mut app = opened("paper_example1.toml");
    assert_eq!(app.round(), 1);
    assert_eq!(app.key(Key::Char(' ')), Effect::Synthesize);
    let _job = app.job(); // the runtime submits it
    assert_eq!(app.round(), 1, "the toggle alone is not a round");
    assert_eq!(app.key(Key::Char('c')), Effect::Cancel);
    assert!(app.accepted.is_empty(), "the cancel undid the toggle");
    assert_eq!(app.round(), 1);
    assert_eq!(press(&mut app, Key::Char('r')), Effect::Synthesize);
    assert_eq!(app.round(), 1, "the same accepted set again");
    assert!(text(&frame(&app, 110, 36)).contains("round 1"));
    press(&mut app, Key::Char(' '));
    assert_eq!(app.round(), 2);
    assert!(text(&frame(&app, 110, 36)).contains("round 2"));
}
