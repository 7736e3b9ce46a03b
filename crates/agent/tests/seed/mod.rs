//! A minimal AIA control loop over the library files `domain/robot.al`, `domain/ti.al`
//! and `domain/aia.lp`, independent of the agent's own loop.
//!
//! It is the smallest loop that exercises the reasoning rules the way the seed's
//! section 2 describes, so that the library files are checked on their own, and the
//! agent's loop (its split mind, its reasoners, its history) is not the only reading of
//! them. Each step `k`:
//! 1. the robot observes the world (`observe`) and the scenario's reports are added;
//! 2. a controller request at `k` (`abandon(my_goal)`) happens instead of an agent action;
//! 3. otherwise the reasoning program (domain + TI + AIA + history, `current_step(k)`,
//!    `explaining(k)`, `step(0..k+max_len+1)`) gives the one intended action;
//! 4. the action is attempted in the world, with the scenario's exogenous events, and
//!    the history records `attempt` and `hpd` (the world is the same translated domain,
//!    one transition from the true state).
//!
//! The activity the agent starts is recorded as facts (`activity_component`,
//! `activity_length`, `activity_goal`) for the following steps, and `max_name` is the
//! number of activities started so far plus one (NOTES.md). Programs are texts in
//! clingo's language (the CR-rules rewritten, [`cr_to_clingo`]), solved by aspire's
//! engine in-process, or by `python3 -m clingo` when `AL_TEST_BACKEND=clingo` (skipped,
//! with the reason printed, when clingo is not installed).

#![allow(dead_code)]

use aspire_base::{SourceMap, Strings};
use aspire_syntax::ast::*;
use std::io::Write as _;
use std::process::{Command, Stdio};

/// What a scenario gives the loop.
pub struct Scenario<'a> {
    /// The translated domain with TI and the goal (no horizon).
    pub domain: &'a str,
    /// The AIA rules, in clingo's language.
    pub aia: &'a str,
    /// The physical fluents true at step 0.
    pub initial: Vec<String>,
    /// History facts at step 0 besides the observations (`obs(locked(library),false,0)`).
    pub told: Vec<String>,
    /// Exogenous actions `(k, action)`, concurrent with the step-k action.
    pub events: Vec<(usize, String)>,
    /// Observation facts `(k, obs(…))` of fluents the robot cannot see.
    pub reports: Vec<(usize, String)>,
    /// Controller actions `(k, action)` (mental exogenous actions).
    pub requests: Vec<(usize, String)>,
    /// The observation facts at step `k` of a true state.
    pub observe: &'a dyn Fn(&[String], usize) -> Vec<String>,
    /// Whether a `holds(f,1)` atom of the world's program is a physical inertial fluent.
    pub physical: &'a dyn Fn(&str) -> bool,
    /// The longest plan.
    pub max_len: usize,
}

/// What happened.
#[derive(Debug, Default)]
pub struct Run {
    /// The actions of the agent (and the controller's, in brackets), with " (fails)"
    /// after an attempt that did not happen.
    pub trace: Vec<String>,
    /// The diagnosis of each step (its `unobserved/2` atoms).
    pub diagnoses: Vec<Vec<String>>,
    /// The plan of each started activity.
    pub plans: Vec<Vec<String>>,
    /// The true state at the end, sorted.
    pub state: Vec<String>,
}

/// One transition of the world: the new state, and whether each action happened.
fn world(s: &Scenario<'_>, state: &[String], actions: &[String]) -> (Vec<String>, Vec<bool>) {
    let mut p = format!("{}\nstep(0..1).\n", s.domain);
    for f in state {
        p.push_str(&format!("holds({f},0).\n"));
    }
    p.push_str("-holds(F,0) :- physical_inertial_fluent(F), not holds(F,0).\n");
    // Mental actions do not change the world; physical ones happen unless impossible.
    for a in actions {
        p.push_str(&format!("tried({a}).\n"));
    }
    p.push_str("happened(A) :- tried(A), physical_agent_action(A), not impossible(A,0).\n");
    p.push_str("happened(A) :- tried(A), physical_exogenous_action(A), not impossible(A,0).\n");
    p.push_str("occurs(A,0) :- happened(A).\n#show holds/2.\n#show happened/1.\n");
    let solved = solve(&p, &[]).expect("the engine ran before");
    let model = solved.best().expect("the world has a next state");
    let mut next: Vec<String> = model
        .iter()
        .filter_map(|a| {
            a.strip_prefix("holds(")?
                .strip_suffix(",1)")
                .map(str::to_string)
        })
        .filter(|f| (s.physical)(f))
        .collect();
    next.sort();
    let happened = actions
        .iter()
        .map(|a| model.contains(&format!("happened({a})")))
        .collect();
    (next, happened)
}

fn at(list: &[(usize, String)], k: usize) -> Vec<String> {
    list.iter()
        .filter(|(s, _)| *s == k)
        .map(|(_, a)| a.clone())
        .collect()
}

fn is_mental(a: &str) -> bool {
    ["start(", "stop(", "select(", "abandon("]
        .iter()
        .any(|p| a.starts_with(p))
        || a == "finish"
}

/// Runs the loop until `finish` (or 30 steps). `None` when the engine is missing.
pub fn run(s: &Scenario<'_>) -> Option<Run> {
    solve("a.", &[])?;
    let mut run = Run::default();
    let mut state = s.initial.clone();
    state.sort();
    let mut history: String = (s.observe)(&state, 0).join("");
    for t in &s.told {
        history.push_str(&format!("{t}.\n"));
    }
    history.push_str("hpd(select(my_goal),true,0).\n");
    let mut step0 = vec!["select(my_goal)".to_string()];
    step0.extend(at(&s.events, 0));
    state = world(s, &state, &step0).0;
    let mut activities = String::new();
    let mut names = 0;
    for k in 1..30 {
        history.push_str(&(s.observe)(&state, k).join(""));
        for r in at(&s.reports, k) {
            history.push_str(&format!("{r}.\n"));
        }
        if let Some(request) = at(&s.requests, k).first() {
            history.push_str(&format!("hpd({request},true,{k}).\n"));
            run.trace.push(format!("[{request}]"));
            let mut acts = vec![request.clone()];
            acts.extend(at(&s.events, k));
            state = world(s, &state, &acts).0;
            continue;
        }
        let program = format!(
            "{}{}{history}{activities}current_step({k}).\nexplaining({k}).\nstep(0..{}).\n",
            s.domain,
            s.aia,
            k + s.max_len + 1
        );
        let max_len = format!("max_len={}", s.max_len);
        let max_name = format!("max_name={}", names + 1);
        let solved = solve(
            &program,
            &["-c", &max_len, "-c", &max_name, "--opt-strategy=usc"],
        )
        .expect("the engine runs");
        let Some(model) = solved.best() else {
            run.trace.push("UNSAT".into());
            break;
        };
        let suffix = format!(",{k})");
        let intended: Vec<&str> = model
            .iter()
            .filter_map(|a| {
                a.strip_prefix("intended_action(")?
                    .strip_suffix(suffix.as_str())
            })
            .collect();
        assert_eq!(
            intended.len(),
            1,
            "one intended action at step {k}: {intended:?}"
        );
        let action = intended[0].to_string();
        run.diagnoses.push(
            model
                .iter()
                .filter(|a| a.starts_with("unobserved("))
                .cloned()
                .collect(),
        );
        if let Some(n) = action
            .strip_prefix("start(")
            .and_then(|r| r.strip_suffix(')'))
        {
            names = n.parse().expect("an activity name");
            let prefix = format!("activity_component({n},");
            let mut components: Vec<(usize, String)> = model
                .iter()
                .filter_map(|a| {
                    let rest = a.strip_prefix(&prefix)?.strip_suffix(')')?;
                    let (i, c) = rest.split_once(',')?;
                    Some((i.parse().ok()?, c.to_string()))
                })
                .collect();
            components.sort();
            for (i, c) in &components {
                activities.push_str(&format!("activity_component({n},{i},{c}).\n"));
            }
            activities.push_str(&format!(
                "activity_length({n},{}).\nactivity_goal({n},my_goal).\n",
                components.len()
            ));
            run.plans
                .push(components.into_iter().map(|(_, c)| c).collect());
        }
        if action == "finish" {
            run.trace.push(action);
            break;
        }
        history.push_str(&format!("attempt({action},{k}).\n"));
        let mut acts = vec![action.clone()];
        acts.extend(at(&s.events, k));
        let (next, happened) = world(s, &state, &acts);
        state = next;
        let ok = is_mental(&action) || happened[0];
        history.push_str(&format!("hpd({action},{ok},{k}).\n"));
        run.trace.push(if ok {
            action
        } else {
            format!("{action} (fails)")
        });
    }
    run.state = state;
    Some(run)
}

/// Compiles AL texts (named files) with `options`; returns the printed program, or the
/// rendered diagnostics as the error.
pub fn compile(
    files: &[(&str, &str)],
    options: &aspire_al::Options,
) -> Result<(String, String), String> {
    let mut sources = SourceMap::new();
    let ids: Vec<_> = files.iter().map(|(n, t)| sources.add(*n, *t)).collect();
    let mut strings = Strings::new();
    match aspire_al::compile_with(&sources, &ids, &mut strings, options) {
        Ok(t) => Ok((
            aspire_syntax::print::program_to_string(&t.program, &strings),
            t.warnings.render(&sources),
        )),
        Err(d) => Err(d.render(&sources)),
    }
}

/// The robot domain and the TI library, translated without a horizon.
pub fn robot_with_ti(extra: &[(&str, &str)]) -> String {
    let mut files = vec![
        ("domain/robot.al", aspire_al::ROBOT_AL),
        (aspire_al::TI_NAME, aspire_al::TI_AL),
    ];
    files.extend_from_slice(extra);
    compile(&files, &aspire_al::Options { horizon: None })
        .expect("the robot and TI compile")
        .0
}

/// Rewrites every CR-rule of an ASP text into clingo's language (see the module docs).
pub fn cr_to_clingo(text: &str) -> String {
    let mut strings = Strings::new();
    let (sources, parse) = aspire_syntax::parse_str("aia.lp", text, &mut strings);
    assert!(
        !parse.diagnostics.has_errors(),
        "{}",
        parse.diagnostics.render(&sources)
    );
    let appl = strings.intern("appl");
    let mut out = Program::default();
    for st in parse.program.statements {
        let StatementKind::CrRule(cr) = &st.kind else {
            out.statements.push(st);
            continue;
        };
        let span = cr.span;
        let name = cr.name.clone().expect("the AIA CR-rules are named");
        let appl_atom = Atom {
            span,
            negated: false,
            name: appl,
            args: vec![name.clone()],
            pool: vec![],
        };
        let lit = |a: &Atom| Literal {
            span,
            sign: Sign::Pos,
            kind: LiteralKind::Atom(a.clone()),
        };
        // { appl(name) } :- body.
        let choice = SetAggregate {
            span,
            sign: Sign::Pos,
            left: None,
            elements: vec![ConditionalLiteral {
                span,
                literal: lit(&appl_atom),
                condition: vec![],
            }],
            right: None,
        };
        let rule = |head, body| Statement {
            span,
            kind: StatementKind::Rule(Rule { span, head, body }),
        };
        out.statements
            .push(rule(Head::Choice(Box::new(choice)), cr.body.clone()));
        // head :- appl(name).
        out.statements.push(rule(
            cr.head.clone(),
            vec![BodyLiteral::Literal(lit(&appl_atom))],
        ));
        // #minimize { w@p, name : appl(name) }.
        let one = Term {
            span,
            kind: TermKind::Int(1),
        };
        let element = OptimizeElement {
            span,
            weight: cr.weight.clone().unwrap_or(one),
            priority: cr.priority.clone(),
            terms: vec![name],
            condition: vec![lit(&appl_atom)],
        };
        let opt = Optimize {
            span,
            maximize: false,
            elements: vec![element],
        };
        out.statements.push(Statement {
            span,
            kind: StatementKind::Optimize(opt),
        });
    }
    aspire_syntax::print::program_to_string(&out, &strings)
}

/// The outcome of a solver run.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Solved {
    /// The answer sets printed, in order (for optimisation, the last is the optimum).
    pub models: Vec<Vec<String>>,
    /// The cost vector of the last model, if there is optimisation.
    pub costs: Option<Vec<i64>>,
    /// The summary word: `SATISFIABLE`, `UNSATISFIABLE`, `OPTIMUM FOUND`.
    pub result: String,
}

impl Solved {
    /// The last (for optimisation: optimal) model, sorted.
    pub fn best(&self) -> Option<Vec<String>> {
        self.models.last().map(|m| {
            let mut m = m.clone();
            m.sort();
            m
        })
    }
}

/// Solves `program` with the extra arguments (`-c name=value`): aspire's engine
/// in-process, or `python3 -m clingo` when `AL_TEST_BACKEND=clingo`; `None` (after
/// printing why) when clingo is asked for and not installed.
pub fn solve(program: &str, args: &[&str]) -> Option<Solved> {
    if std::env::var("AL_TEST_BACKEND").as_deref() == Ok("clingo") {
        return solve_with_clingo(program, args);
    }
    let mut options = aspire_engine::Options::default();
    let mut it = args.iter();
    while let Some(a) = it.next() {
        if *a == "-c" {
            let def = it.next().expect("-c has a value");
            let (n, v) = def.split_once('=').expect("-c name=value");
            options.consts.push((n.to_string(), v.to_string()));
        }
    }
    let mut ctl = aspire_engine::Control::new(options);
    ctl.add_text("<program>", program);
    if let Err(e) = ctl.ground() {
        panic!("{e}\n{}", ctl.diagnostics().render(ctl.sources()));
    }
    let mut models = Vec::new();
    let mut costs = None;
    let summary = ctl
        .solve(&[], &mut |c, m| {
            models.push(c.shown_strings(m));
            if !m.costs.is_empty() {
                costs = Some(m.costs.clone());
            }
            true
        })
        .expect("the program solves");
    let result = match (models.is_empty(), costs.is_some(), summary.exhausted) {
        (true, _, _) => "UNSATISFIABLE",
        (false, true, true) => "OPTIMUM FOUND",
        _ => "SATISFIABLE",
    };
    Some(Solved {
        models,
        costs,
        result: result.to_string(),
    })
}

/// [`solve`] with `python3 -m clingo`.
fn solve_with_clingo(program: &str, args: &[&str]) -> Option<Solved> {
    let ok = Command::new("python3")
        .args(["-c", "import clingo"])
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .status()
        .is_ok_and(|s| s.success());
    if !ok {
        eprintln!("skipped: python3 with the clingo module is not installed");
        return None;
    }
    let mut child = Command::new("python3")
        .args(["-m", "clingo"])
        .args(args)
        .arg("-")
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("clingo starts");
    child
        .stdin
        .take()
        .expect("stdin is piped")
        .write_all(program.as_bytes())
        .expect("the program is written");
    let out = child.wait_with_output().expect("clingo finishes");
    let stdout = String::from_utf8_lossy(&out.stdout).into_owned();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        !stderr.contains("error"),
        "clingo reported an error:\n{stderr}"
    );
    Some(parse_output(&stdout))
}

/// Parses clingo's text output.
fn parse_output(text: &str) -> Solved {
    let mut models = Vec::new();
    let mut costs = None;
    let mut result = String::new();
    let mut lines = text.lines();
    while let Some(line) = lines.next() {
        if line.starts_with("Answer:") {
            let atoms = lines.next().unwrap_or("");
            models.push(atoms.split_whitespace().map(str::to_string).collect());
        } else if let Some(rest) = line.strip_prefix("Optimization:") {
            costs = Some(
                rest.split_whitespace()
                    .filter_map(|c| c.parse().ok())
                    .collect(),
            );
        } else if matches!(
            line,
            "SATISFIABLE" | "UNSATISFIABLE" | "OPTIMUM FOUND" | "UNKNOWN"
        ) {
            result = line.to_string();
        }
    }
    Solved {
        models,
        costs,
        result,
    }
}
