//! The trigger conditions on small states: parsing with spans, the domain check's
//! messages, and the candidates of a condition.

use super::*;
use crate::scenario::Item;
use aspire_base::{Diagnostics, SourceMap};
use std::collections::{BTreeMap, BTreeSet};

/// A vocabulary like the robot's: two books, three rooms.
fn vocab() -> Vocabulary {
    let rooms = ["kitchen", "library", "office"];
    let mut fluents = Vec::new();
    for t in ["book1", "book2", "rob1"] {
        for r in rooms {
            fluents.push(format!("loc({t},{r})"));
        }
    }
    fluents.extend(["in_hand(rob1,book1)".into(), "in_hand(rob1,book2)".into()]);
    fluents.push("locked(library)".into());
    fluents.sort();
    let mut sorts = BTreeMap::new();
    sorts.insert("book".to_string(), vec!["book1".into(), "book2".into()]);
    sorts.insert(
        "room".to_string(),
        rooms.iter().map(|r| r.to_string()).collect::<Vec<_>>(),
    );
    let mut exogenous = BTreeSet::new();
    for b in ["book1", "book2"] {
        for r in rooms {
            exogenous.insert(format!("exo_move({b},{r})"));
        }
    }
    exogenous.insert("exo_lock(library)".to_string());
    let agent = vec![
        "put_down(rob1,book1)".to_string(),
        "move(rob1,kitchen)".into(),
    ];
    Vocabulary::new(&fluents, sorts.iter(), &exogenous, &agent)
}

/// A source file holding `when` and `action` as TOML strings, and their items.
fn items(when: &[&str], action: &str) -> (SourceMap, Vec<Item>, Item) {
    let mut text = String::from("when = [");
    let mut spans = Vec::new();
    for w in when {
        let start = text.len() + 1;
        text.push_str(&format!("\"{w}\", "));
        spans.push((start, start + w.len()));
    }
    text.push_str("]\naction = \"");
    let a = text.len();
    text.push_str(action);
    text.push_str("\"\n");
    let mut sources = SourceMap::new();
    let file = sources.add("s.toml", text);
    let mk = |t: &str, (s, e): (usize, usize)| Item {
        text: t.to_string(),
        span: aspire_base::Span::new(file, s as u32, e as u32),
    };
    let when = when.iter().zip(spans).map(|(w, s)| mk(w, s)).collect();
    let action = mk(action, (a, a + action.len()));
    (sources, when, action)
}

/// The candidates of a condition on a state and an attempt, or the rendered errors.
fn run(
    when: &[&str],
    action: &str,
    state: &[&str],
    attempt: Option<&str>,
) -> Result<Vec<String>, String> {
    let (sources, when, action) = items(when, action);
    let mut diags = Diagnostics::new();
    let cond = parse_condition(&when, &sources, &mut diags);
    let template = parse_template(&action, &sources, &mut diags);
    let v = vocab();
    if let (Some(c), Some(t)) = (&cond, &template) {
        check(c, t, &v, &mut diags);
    }
    if diags.has_errors() {
        return Err(diags.iter().map(|d| d.render_plain(&sources)).collect());
    }
    let state: BTreeSet<String> = state.iter().map(|s| s.to_string()).collect();
    let attempt = attempt.and_then(Value::parse);
    let sit = Situation {
        state: &state,
        attempt: attempt.as_ref(),
    };
    Ok(instances(&cond.unwrap(), &template.unwrap(), &v, &sit))
}

const STATE: &[&str] = &[
    "loc(rob1,kitchen)",
    "loc(book1,kitchen)",
    "loc(book2,library)",
    "in_hand(rob1,book1)",
];

#[test]
fn values_print_as_clingo_prints_them() {
    for t in ["loc(book1,library)", "f(-3,\"s\",g(a))", "finish", "7"] {
        assert_eq!(Value::parse(t).unwrap().to_string(), t);
    }
    assert!(Value::parse("f(X)").is_none() && Value::parse("f(a) g").is_none());
}

#[test]
fn a_put_down_moves_the_first_book_not_in_the_library() {
    let when = ["attempt(put_down(rob1,_)) and not locked(library), #book(B), -loc(B,library)"];
    let got = run(
        &when,
        "exo_move(B,library)",
        STATE,
        Some("put_down(rob1,book1)"),
    );
    assert_eq!(got.unwrap(), ["exo_move(book1,library)"]);
    // Not at another action, nor when the library is locked.
    assert_eq!(
        run(
            &when,
            "exo_move(B,library)",
            STATE,
            Some("move(rob1,kitchen)")
        )
        .unwrap(),
        Vec::<String>::new()
    );
    let mut locked = STATE.to_vec();
    locked.push("locked(library)");
    assert!(
        run(
            &when,
            "exo_move(B,library)",
            &locked,
            Some("put_down(rob1,book1)")
        )
        .unwrap()
        .is_empty()
    );
}

#[test]
fn comparisons_not_and_alternatives() {
    // A book in the robot's room, not held, moved to any other room.
    let when = [
        "loc(rob1,L), loc(B,L), #book(B), not in_hand(rob1,B), #room(L2), L2 != L",
        "locked(library), #book(B), #room(L2), L2 = office",
    ];
    let state = [
        "loc(rob1,kitchen)",
        "loc(book1,kitchen)",
        "loc(book2,kitchen)",
        "in_hand(rob1,book1)",
    ];
    assert_eq!(
        run(&when, "exo_move(B,L2)", &state, None).unwrap(),
        ["exo_move(book2,library)", "exo_move(book2,office)"]
    );
    let mut state = state.to_vec();
    state.push("locked(library)");
    assert_eq!(
        run(&when, "exo_move(B,L2)", &state, None).unwrap(),
        [
            "exo_move(book1,office)",
            "exo_move(book2,library)",
            "exo_move(book2,office)"
        ]
    );
    // A variable standing for the whole action.
    let got = run(
        &["attempt(A), A = move(rob1,kitchen), -locked(library)"],
        "exo_lock(library)",
        STATE,
        Some("move(rob1,kitchen)"),
    );
    assert_eq!(got.unwrap(), ["exo_lock(library)"]);
}

#[test]
fn errors_point_into_the_file() {
    let e = run(&["loc(B,L), #shelf(B)"], "exo_move(B,L)", STATE, None).unwrap_err();
    assert!(
        e.contains("s.toml:1:21-26: error: unknown sort 'shelf'"),
        "{e}"
    );
    let e = run(&["loc(B)"], "exo_move(B,kitchen)", STATE, None).unwrap_err();
    assert!(
        e.contains("s.toml:1:10-16: error: unknown fluent 'loc/1'"),
        "{e}"
    );
    let e = run(&["#book(B), not loc(B,L)"], "exo_move(B,L)", STATE, None).unwrap_err();
    assert!(
        e.contains("s.toml:1:30-31: error: unsafe variable 'L'"),
        "{e}"
    );
    assert!(
        e.contains("s.toml:2:22-23: error: unsafe variable 'L'"),
        "{e}"
    );
    let e = run(
        &["#book(B) or loc(B,kitchen)"],
        "exo_move(B,kitchen)",
        STATE,
        None,
    )
    .unwrap_err();
    assert!(
        e.contains("s.toml:1:19-21: error: invalid condition: unexpected 'or', expecting ',' or 'and' between literals"),
        "{e}"
    );
    let e = run(&["loc(B,"], "exo_move(B,kitchen)", STATE, None).unwrap_err();
    assert!(
        e.contains("s.toml:1:16-17: error: invalid condition: unexpected the end of the text"),
        "{e}"
    );
    let e = run(&["#book(B)"], "exo_fly(B)", STATE, None).unwrap_err();
    assert!(
        e.contains("error: unknown exogenous action 'exo_fly/1'"),
        "{e}"
    );
    let e = run(&["#book(B) $"], "exo_move(B,_)", STATE, None).unwrap_err();
    assert!(
        e.contains("s.toml:1:19-20: error: invalid condition: unexpected character '$'"),
        "{e}"
    );
    let e = run(&["attempt(fly(rob1))"], "exo_lock(library)", STATE, None).unwrap_err();
    assert!(e.contains("error: unknown agent action 'fly/1'"), "{e}");
}
