//! The parser against clingo's behaviour (each case measured with clingo 5.8.3).

use super::*;

fn run(args: &[&str]) -> Args {
    match parse(args.iter().copied()) {
        Ok(Command::Run(a)) => *a,
        other => panic!("{args:?}: {other:?}"),
    }
}

fn error(args: &[&str]) -> String {
    match parse(args.iter().copied()) {
        Err(e) => e.to_string(),
        other => panic!("{args:?} should fail: {other:?}"),
    }
}

#[test]
fn positional_integers_are_the_model_count() {
    let a = run(&["0", "queens.lp"]);
    assert_eq!(
        (a.models, a.files.clone()),
        (Some(0), vec!["queens.lp".into()])
    );
    assert_eq!(run(&["queens.lp", "3"]).models, Some(3));
    assert_eq!(
        run(&["-n", "-1"]).models,
        None,
        "a negative count is the default"
    );
    assert_eq!(
        error(&["1", "2"]),
        "In context '<aspire>': multiple occurrences: 'models'"
    );
}

#[test]
fn option_forms() {
    assert_eq!(run(&["-n", "5"]).models, Some(5));
    assert_eq!(run(&["-n5"]).models, Some(5));
    assert_eq!(run(&["--models=5"]).models, Some(5));
    assert_eq!(run(&["--models", "5"]).models, Some(5));
    assert_eq!(
        run(&["--models=", "5"]).models,
        Some(5),
        "an empty value takes the next"
    );
    assert_eq!(
        run(&["-c", "n=3", "-cm=f(x)"]).consts,
        vec!["n=3", "m=f(x)"]
    );
    assert_eq!(run(&["-Wnone"]).warnings, Warnings::NONE);
    let w = run(&["-W", "none", "-W", "atom-undefined"]).warnings;
    assert!(w.atom_undefined && !w.operation_undefined);
    assert_eq!(run(&["--stats"]).stats, 1);
    assert_eq!(run(&["-s2"]).stats, 2);
    assert_eq!(run(&["--stats=3"]).stats, 2);
    assert_eq!(
        run(&["-q"]).quiet(),
        Quiet {
            models: 2,
            costs: 2,
            calls: 2
        }
    );
    assert_eq!(
        run(&["-q1"]).quiet(),
        Quiet {
            models: 1,
            costs: 1,
            calls: 2
        }
    );
    assert_eq!(
        run(&["--quiet=1,0"]).quiet(),
        Quiet {
            models: 1,
            costs: 0,
            calls: 2
        }
    );
    assert_eq!(run(&["--quiet=3"]).quiet().models, 2);
    let a = run(&["--opt-mode=enum,3,4"]);
    assert_eq!((a.opt_mode, a.opt_bounds), (OptMode::Enum, vec![3, 4]));
    assert_eq!(run(&["--project"]).project, Some(ProjectMode::Auto));
    assert_eq!(run(&["--no-project"]).project, None);
    assert_eq!(run(&["--time-limit=2"]).time_limit, Some(2));
    assert_eq!(run(&["--time-limit=-1"]).time_limit, None);
    assert_eq!(run(&["-e", "brave"]).enum_mode, EnumMode::Brave);
    assert_eq!(run(&["--outf=7"]).outf, Outf::Text);
    assert!(run(&["--tex"]).text, "a unique prefix");
    assert_eq!(
        run(&["-V"]).verbose,
        u32::MAX,
        "-V alone is the highest level"
    );
    assert_eq!(
        run(&["-V", "2"]).models,
        Some(2),
        "-V takes no separate value"
    );
    assert_eq!(
        run(&["--opt-str=usc"]).search.opt_strategy,
        Some(OptStrategy::Usc)
    );
    assert_eq!(run(&["--no-init-mo"]).files, Vec::<String>::new());
}

#[test]
fn double_dash_ends_the_command_line() {
    let a = run(&["t.lp", "--", "-n", "x.lp"]);
    assert_eq!((a.files, a.models), (vec!["t.lp".to_string()], None));
    assert_eq!(run(&["-"]).files, vec!["-"]);
}

#[test]
fn errors_are_clingos() {
    assert_eq!(
        error(&["--foo"]),
        "In context '<aspire>': unknown option: 'foo'"
    );
    assert_eq!(
        error(&["-x"]),
        "In context '<aspire>': unknown option: '-x'"
    );
    assert_eq!(
        error(&["--no-i"]),
        "In context '<aspire>': unknown option: 'no-i'"
    );
    assert_eq!(
        error(&["--m"]),
        "In context '<aspire>': ambiguous option: 'm' could be:\n  mode\n  models\n"
    );
    assert_eq!(error(&["-n"]), "SyntaxError: 'n' requires a value!");
    assert_eq!(error(&["--mode"]), "SyntaxError: 'mode' requires a value!");
    assert_eq!(
        error(&["--text=1"]),
        "SyntaxError: 'text' does not take a value!"
    );
    assert_eq!(
        error(&["-n", "x"]),
        "In context '<aspire>': 'x' invalid value for: 'models'"
    );
    assert_eq!(
        error(&["-n=1"]),
        "In context '<aspire>': '=1' invalid value for: 'models'"
    );
    assert_eq!(
        error(&["--heuristic=Foo", "--foo"]),
        "In context '<aspire>': unknown option: 'foo'",
        "unknown options are reported before values"
    );
    assert_eq!(
        error(&["--heuristic=Foo", "--restarts=x"]),
        "In context '<aspire>': 'Foo' invalid value for: 'heuristic'"
    );
    assert_eq!(
        error(&["--seed=1", "--seed=2"]),
        "In context '<aspire>': multiple occurrences: 'seed'"
    );
    assert_eq!(
        error(&["--warn=none,all"]),
        "In context '<aspire>': 'none,all' invalid value for: 'warn'"
    );
    assert_eq!(
        error(&["--time-limit=1.5"]),
        "In context '<aspire>': '1.5' invalid value for: 'time-limit'"
    );
    assert_eq!(
        error(&["--configuration=nofile"]),
        "Could not open config file 'nofile'"
    );
    assert!(error(&["--heuristic=Berkmin"]).contains("not supported by aspire"));
    assert!(error(&["--lookahead"]).contains("not supported by aspire"));
    assert_eq!(
        run(&["--no-lookahead"]).files.len(),
        0,
        "the off value is accepted"
    );
}

#[test]
fn subcommands_have_their_own_options() {
    match parse(["agent", "run", "--json", "domain/scenarios"]) {
        Ok(Command::Agent(a)) => {
            assert!(a.json && !a.stats);
            assert_eq!(a.paths, vec!["domain/scenarios"]);
        }
        other => panic!("{other:?}"),
    }
    match parse(["agent", "run", "--controller=tp", "s.toml"]) {
        Ok(Command::Agent(a)) => {
            assert_eq!(a.controller, Some(aspire_agent::Controller::Tp));
        }
        other => panic!("{other:?}"),
    }
    assert!(parse(["agent", "run", "--controller=bdi"]).is_err());
    assert_eq!(parse(["agent", "--help"]), Ok(Command::AgentHelp));
    assert_eq!(parse(["agent", "run", "--help"]), Ok(Command::AgentHelp));
    assert!(
        parse(["agent", "run", "-n", "3"]).is_err(),
        "clingo's options are not the agent's"
    );
    assert!(parse(["agent"]).is_err());
    assert!(matches!(parse(["al", "robot.al"]), Ok(Command::Al(_))));
    assert_eq!(parse(["--help=3"]), Ok(Command::Help(3)));
    assert!(parse(["--help=4"]).is_err());
    assert_eq!(parse(["-vq"]), Ok(Command::Version));
}

#[test]
fn the_option_page_lists_every_option() {
    let page = include_str!("../../../../docs/cli.md");
    for o in CLINGO.options {
        assert!(
            page.contains(&format!("--{}", o.name)) || page.contains(&format!("--[no-]{}", o.name)),
            "docs/cli.md does not list --{}",
            o.name
        );
    }
}

#[test]
fn every_option_of_clingo_is_in_the_table() {
    // clingo 5.8.3's options, as its ambiguous-prefix errors list them.
    const CLINGO_OPTIONS: &str = "acyc-prop backprop berk-huang block-restarts compute configuration const \
        contraction counter-restarts del-cfl del-estimate del-glue del-grow del-init del-max \
        del-on-restart deletion distribute dlp-old-map dom-mod enum-mode eq eq-dfs fast-exit file \
        forget-on-step global-restarts hcc-out help heuristic init-moms init-watches integrate \
        learn-explicit lemma-in lemma-out lemma-out-dom lemma-out-lbd lemma-out-max lemma-out-txt \
        local-restarts lookahead loops mode models nant no-gamma no-lookback no-ufs-check number \
        opt-heuristic opt-mode opt-sat opt-stop opt-strategy opt-usc-shrink otfs out-atomf \
        out-hide-aux out-ifs outf output output-debug parallel-mode parse-ext parse-maxsat \
        partial-check pre preserve-facts print-portfolio project quiet rand-freq rand-prob \
        reify-sccs reify-steps reset-restarts restart-on-model restarts reverse-arcs \
        rewrite-minimize sat-prepro save-progress score-other score-res seed share show-preds \
        shuffle sign-def sign-def-disj sign-fix single-shot solve-limit stats strengthen \
        supp-models tester text time-limit trans-ext update-act update-lbd update-mode verbose \
        version vsids-acids vsids-progress warn";
    let ours: Vec<&str> = CLINGO.options.iter().map(|o| o.name).collect();
    for name in CLINGO_OPTIONS.split_whitespace() {
        assert!(ours.contains(&name), "{name} is missing");
    }
    for o in CLINGO.options {
        assert!(
            CLINGO_OPTIONS.split_whitespace().any(|n| n == o.name) || o.support == Support::Ours,
            "{} is not clingo's",
            o.name
        );
        assert_eq!(
            o.help.is_empty(),
            matches!(o.support, Support::Refused | Support::OffOnly) || o.level == 3,
            "{}: only refused options have no help",
            o.name
        );
    }
}
