//! The `--help` texts, printed from the option tables in clingo's layout.
//!
//! `--help[=n]` lists the options aspire supports (the same as clingo's, mapped onto
//! aspire's settings, or aspire's own) whose help level is below `n`, group by group in
//! clingo's order; each line is libpotassco's `DefaultFormat`: `--[no-]name`,
//! `[=<arg>]` for an implicit value, `,-a` for an alias, `=<arg>` or ` <arg>` for a
//! required one, `|no` for a negatable value, padded to the widest shown option. The
//! options aspire refuses are not listed; `docs/cli.md` lists every option of clingo
//! with aspire's support.

use crate::args::{CLINGO, Kind, Spec, Support};

/// The help text of level `level` (1 basic, 2 more, 3 all).
pub fn text(level: u8) -> String {
    let shown = |o: &Spec<crate::args::Args>| {
        matches!(o.support, Support::Same | Support::Mapped | Support::Ours)
            && !o.help.is_empty()
            && o.level < level
            && group_level(o.group) < level
    };
    let width = CLINGO
        .options
        .iter()
        .filter(|o| shown(o))
        .map(|o| column(o).len())
        .max()
        .unwrap_or(0);
    let mut out = format!("aspire version {}\n", env!("CARGO_PKG_VERSION"));
    out.push_str(USAGE);
    for (group, _) in crate::args::GROUPS {
        let options: Vec<_> = CLINGO
            .options
            .iter()
            .filter(|o| o.group == *group && shown(o))
            .collect();
        if options.is_empty() {
            continue;
        }
        out.push_str(&format!("\n{group}:\n\n"));
        for o in options {
            let mut lines = o.help.lines();
            let first = lines.next().unwrap_or("");
            out.push_str(&format!("{:<width$}: {first}\n", column(o)));
            for l in lines {
                out.push_str(&format!("      {l}\n"));
            }
        }
    }
    out.push_str(&format!("\n{}", FOOTER));
    if level < 3 {
        out.push_str(&format!(
            "\nType 'aspire --help={}' for more options.\n",
            level + 1
        ));
    }
    out
}

fn group_level(group: &str) -> u8 {
    crate::args::GROUPS
        .iter()
        .find(|(g, _)| *g == group)
        .map_or(0, |(_, l)| *l)
}

/// The option column, as libpotassco formats it.
fn column<T>(o: &Spec<T>) -> String {
    let neg_flag = o.negatable && o.arg.is_empty();
    let no = if o.negatable && !o.arg.is_empty() {
        "|no"
    } else {
        ""
    };
    let mut s = format!("  --{}{}", if neg_flag { "[no-]" } else { "" }, o.name);
    let implicit = matches!(o.kind, Kind::Implicit(_) | Kind::Flag);
    if implicit && !o.arg.is_empty() {
        s.push_str(&format!("[={}{no}]", o.arg));
    }
    if let Some(c) = o.alias {
        s.push_str(&format!(",-{c}"));
    }
    if !implicit {
        let sep = if o.alias.is_some() { ' ' } else { '=' };
        s.push_str(&format!("{sep}{}{no}", o.arg));
    }
    s
}

const USAGE: &str = "\
usage: aspire [number] [options] [files]
       aspire al FILE.al...              print the ASP translation of AL files
       aspire agent run [--json] [--stats] [--trace] [FILE.toml|DIR]...
                                         run agent scenarios (default: the six
                                         robot scenarios of the built-in domain)
";

const FOOTER: &str = "\
Files: .lp programs (clingo's language with CR-rules), .al action descriptions, or
aspif; '-' or none: standard input. A number among the files is the number of models.

Options of clingo that aspire refuses, and how each search option maps onto aspire's
solver: docs/cli.md.

Exit codes (as clingo): 10 satisfiable, 20 unsatisfiable, 30 satisfiable and all
models found or the optimum proven, 1 interrupted (added to the others), 65 an error
in the input, 1 an error in the command line.
";

/// The help of `aspire agent`.
pub const AGENT: &str = "\
usage: aspire agent run [--json] [--stats] [--trace] [--controller=ati|tp] [FILE.toml|DIR]...

Runs scenarios of the intentional agent: each scenario file (or every *.toml of a
directory, in name order) is run step by step; without paths, the six robot scenarios
of the built-in domain.

Options:

  --json         : print JSON lines (a start record, one record per step, a summary;
                   the schema is docs/agent-json.md)
  --stats,-s     : print the times of each step (wait, ground, solve split into
                   build, search and optimise), its ground atoms and rules, and
                   the process's memory (resident set, and its peak)
  --trace        : print the whole trace of a long run (one past 1000 steps); a
                   long run's text output is otherwise a progress line on standard
                   error (when it is a terminal) and the run's summary
  --controller=C : who acts, whatever the scenarios say: ati (the intentional agent)
                   or tp (the traditional planner)
  --help,-h      : print this help and exit

Reading the trace: a step is one line `step K ACTOR ACTION`, then
  observed    what the robot saw at step K, before the step's action (its sensor
              model on the true state, what it is told, the reports of step K)
  diagnosis   the unobserved exogenous actions (action@step) the agent assumes to
              explain all it observed so far; it keeps one explanation while it
              stays among the best, and `none` needs none
  believes    the physical fluents it believes true at step K
  plan        the plan of an activity it starts
  events      the scenario's exogenous events that happened at step K, unseen
  impossible  the scenario's events of step K that could not happen
  note        why the agent stopped, when it had no consistent intention
An action marked `(failed: it did not happen)` was attempted but impossible in the
world. Warnings about the scenario and its domain go to standard error.

Exit codes: 0 every scenario ran, 65 an error in a scenario or its domain, 1 an error
in the command line.
";

/// The help of `aspire agent trials`.
pub const TRIALS: &str = "\
usage: aspire agent trials [--csv FILE] [--svg FILE] [--jobs N] SPEC.toml

Runs batch trials: every initial state of every scenario of the trial specification,
once with each of its controllers (the intentional agent, ati, and the traditional
planner, tp), in parallel on every core. Prints a summary table per scenario (the
ratios of the two controllers' measures, averaged over the pairs, and their accuracy);
docs/trials.md describes the specification and the measures.

Options:

  --csv FILE  : write one row per trial and controller to FILE
  --svg FILE  : write a chart of the execution-unit ratios and accuracies to FILE
  --jobs,-j N : run N threads (0: one per core) [0]
  --help,-h   : print this help and exit
";

/// The help of `aspire al`.
pub const AL: &str = "\
usage: aspire al [options] FILE.al...

Prints the ASP translation of AL files, compiled together as one domain.

Options:

  --warn,-W <warn>: enable/disable warnings (as for solving)
  --help,-h       : print this help and exit
";
