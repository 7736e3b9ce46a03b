//! A generator of corridor worlds: the robot domain scaled up, for benchmarks and tests.
//!
//! `R` rooms `r1 … rR` side by side (`next_to(ri, ri+1)`), the last one lockable; `B`
//! books `b1 … bB`; one robot. The laws are the robot domain's (`domain/robot.al`), with
//! one default: a book is in room `r1` unless known otherwise. The robot senses as in the
//! robot domain (its location, the books in its room, what it holds).
//!
//! The scenario: the robot starts in `r1`; `b1` is in `r2`, `b2` in `r3`, the other books
//! spread over the corridor (book `bi` in `r(1 + (3i mod R))`); the robot is told where
//! every book is, and its goal is to bring `b1` and `b2` to `r1` (nine actions). Somebody
//! moves `b1` to `r3` at step 2 (unobserved); the robot, in `r2` at step 3, sees it gone
//! and is told where it is, so that it diagnoses, stops, and replans once (ten actions).
//! The other books only make the world (and every reasoning call) bigger.

use crate::scenario::DomainRef;
use std::fmt::Write as _;

/// The size of a corridor world.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub struct Corridor {
    /// Number of rooms [range 3..].
    pub rooms: u32,
    /// Number of books [range 2..].
    pub books: u32,
    /// The plan-length bound of the scenario.
    pub max_len: u32,
}

impl Corridor {
    /// The AL text of the physical domain.
    pub fn domain_al(&self) -> String {
        let r = self.rooms.max(3);
        let b = self.books.max(2);
        let mut t = String::new();
        let _ = writeln!(t, "% A corridor of {r} rooms with {b} books (generated).");
        let _ = writeln!(t, "sort secure_room = {{r{r}}}.");
        let others: Vec<String> = (1..r).map(|i| format!("r{i}")).collect();
        let _ = writeln!(t, "sort room = secure_room + {{{}}}.", others.join(", "));
        let _ = writeln!(t, "sort robot = {{rob1}}.");
        let books: Vec<String> = (1..=b).map(|i| format!("b{i}")).collect();
        let _ = writeln!(t, "sort book = {{{}}}.", books.join(", "));
        t.push_str(
            "sort object = book.\nsort thing = object + robot.\nstatic next_to(room, room).\n",
        );
        for i in 1..r {
            let _ = writeln!(t, "next_to(r{i}, r{}).", i + 1);
        }
        t.push_str(CORRIDOR_LAWS);
        t
    }

    /// The scenario text (its `domain` field is replaced by [`Corridor::domain`]).
    pub fn scenario(&self) -> String {
        let r = self.rooms.max(3);
        let b = self.books.max(2);
        let room = |i: u32| match i {
            1 => 2,
            2 => 3,
            _ => 1 + (3 * i) % r,
        };
        let mut holds = vec!["\"loc(rob1,r1)\"".to_string()];
        let mut told = vec![format!("\"-locked(r{r})\"")];
        for i in 1..=b {
            holds.push(format!("\"loc(b{i},r{})\"", room(i)));
            told.push(format!("\"loc(b{i},r{})\"", room(i)));
        }
        let mut t = String::new();
        let _ = writeln!(
            t,
            "name = \"Corridor R={r} B={b} max_len={}\"",
            self.max_len
        );
        let _ = writeln!(
            t,
            "domain = \"corridor.al\"\nmax_len = {}\nmax_steps = 200\n",
            self.max_len
        );
        let _ = writeln!(t, "[world]\nholds = [{}]\n", holds.join(", "));
        let _ = writeln!(
            t,
            "[agent]\ngoal = [\"loc(b1,r1)\", \"loc(b2,r1)\"]\ntold = [{}]\n",
            told.join(", ")
        );
        t.push_str("[[event]]\nstep = 2\naction = \"exo_move(b1,r3)\"\n\n");
        t.push_str("[[report]]\nstep = 3\nfluent = \"loc(b1,r3)\"\nvalue = true\n");
        t
    }

    /// The in-memory domain for [`crate::run_text_with_domain`].
    pub fn domain(&self) -> DomainRef {
        DomainRef::Inline {
            name: format!("corridor-r{}-b{}.al", self.rooms, self.books),
            al: self.domain_al(),
            sensors: crate::sensors::ROBOT_SENSORS_LP.to_string(),
        }
    }
}

/// The laws of the robot domain, with the corridor's single default.
const CORRIDOR_LAWS: &str = "\
inertial loc(thing, room).
inertial in_hand(robot, object).
inertial locked(secure_room).
action move(robot, room).
action pickup(robot, object).
action put_down(robot, object).
action unlock(robot, secure_room).
exogenous exo_move(object, room).
exogenous exo_lock(secure_room).
move(R, L) causes loc(R, L).
pickup(R, O) causes in_hand(R, O).
put_down(R, O) causes -in_hand(R, O).
unlock(R, L) causes -locked(L).
exo_lock(L) causes locked(L).
exo_move(O, L) causes loc(O, L).
next_to(L1, L2) if next_to(L2, L1).
-loc(T, L2) if loc(T, L1), L1 != L2.
loc(O, L) if loc(R, L), in_hand(R, O).
-in_hand(R, O1) if in_hand(R, O2), O1 != O2.
impossible move(R, L) if loc(R, L).
impossible move(R, L2) if loc(R, L1), -next_to(L1, L2).
impossible move(R, L2) if loc(R, L1), locked(L1).
impossible move(R, L) if locked(L).
impossible unlock(R, L) if -locked(L).
impossible unlock(R, L1) if loc(R, L2), -next_to(L2, L1), L2 != L1.
impossible put_down(R, O) if -in_hand(R, O).
impossible pickup(R, O1) if in_hand(R, O2).
impossible pickup(R, O) if loc(R, L1), loc(O, L2), L1 != L2.
impossible exo_move(O, L) if loc(O, L).
impossible exo_move(O, L) if locked(L).
impossible exo_move(O, L2) if loc(O, L1), locked(L1).
impossible exo_move(O, L) if in_hand(R, O).
impossible exo_lock(L) if locked(L).
loc(O, r1) if #book(O), not -loc(O, r1).
";

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_small_corridor_reaches_its_goal() {
        // The shortest plan has nine actions: move(r2), pickup(b1), move(r1),
        // put_down(b1), move(r2), move(r3), pickup(b2), move(r2), move(r1) (the robot
        // holds one book at a time), so with max_len = 8 the goal is rightly futile.
        let c = Corridor {
            rooms: 4,
            books: 2,
            max_len: 10,
        };
        let t = crate::run_text_with_domain(
            "corridor.toml",
            &c.scenario(),
            c.domain(),
            &crate::Config::default(),
        )
        .unwrap_or_else(|e| panic!("{e}"));
        assert!(t.goal_reached, "{}", crate::trace::text(&t, false));
        assert_eq!(t.outcome, crate::Outcome::Finished);
    }
}
