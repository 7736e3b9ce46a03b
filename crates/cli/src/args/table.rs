//! The option tables: every option of clingo 5.8 (its `--help=3` list and the hidden
//! ones its prefix errors name), aspire's own, and those of the subcommands.
//!
//! The order is clingo's help order; the help levels are clingo's (`@1` of clasp is
//! level 1, and a group's level raises those of its options). Options aspire refuses
//! carry no help text: `--help` lists what aspire does.

use super::basic::{self as b, off_only, refuse};
use super::parse::{Kind, Spec, Support, Table};
use super::{AgentArgs, AlArgs, Args, Bad, TrialsArgs, clasp as s};

use Kind::{Flag, Implicit, Required};
use Support::{Mapped, OffOnly, Ours, Refused};

const CONFIG: &str = "Clasp.Config Options";
const CONTEXT: &str = "Clasp.Context Options";
const ASP: &str = "Clasp.ASP Options";
const SOLVING: &str = "Clasp.Solving Options";
const SEARCH: &str = "Clasp.Search Options";
const LOOKBACK: &str = "Clasp.Lookback Options";
const GRINGO: &str = "Gringo Options";
const BASIC: &str = "Basic Options";
const OURS: &str = "aspire Options";

/// The help groups in order, with the level below which a group is not shown.
pub(crate) const GROUPS: &[(&str, u8)] = &[
    (CONFIG, 0),
    (CONTEXT, 1),
    (ASP, 1),
    (SOLVING, 0),
    (SEARCH, 1),
    (LOOKBACK, 1),
    (GRINGO, 0),
    (BASIC, 0),
    (OURS, 0),
];

type O = Spec<Args>;

const fn o(name: &'static str, kind: Kind, apply: fn(&mut Args, &str) -> Result<(), Bad>) -> O {
    Spec::new(name, None, kind, apply)
}

const fn a(
    name: &'static str,
    alias: char,
    kind: Kind,
    apply: fn(&mut Args, &str) -> Result<(), Bad>,
) -> O {
    Spec::new(name, Some(alias), kind, apply)
}

/// An option aspire refuses (its value is not looked at).
const fn no(name: &'static str, kind: Kind, apply: fn(&mut Args, &str) -> Result<(), Bad>) -> O {
    Spec::new(name, None, kind, apply).support(Refused)
}

/// An option whose off value is accepted.
const fn off(name: &'static str, kind: Kind, apply: fn(&mut Args, &str) -> Result<(), Bad>) -> O {
    Spec::new(name, None, kind, apply).support(OffOnly)
}

/// clingo's options, and aspire's own.
pub(crate) const CLINGO: Table<Args> = Table {
    context: "<aspire>",
    options: &[
        // Clasp.Config Options
        o("configuration", Required, |a, v| {
            s::configuration(&mut a.search, v)
        })
        .support(Mapped)
        .help(
            0,
            CONFIG,
            "<arg>",
            "Set default configuration [auto]\n\
                <arg>: {auto|frumpy|jumpy|tweety|handy|crafty|trendy|many}\n  \
                auto  : aspire's own defaults\n  \
                many  : aspire's own defaults (one thread)\n  \
                others: clasp's preset, as far as aspire has its settings\n          \
                (heuristic decay, restarts, deletion, glue, save-progress;\n          \
                see docs/cli.md)",
        ),
        no("tester", Required, |_, _| {
            refuse("there is no tester solver")
        }),
        a("stats", 's', Implicit("1"), b::stats).help(
            0,
            CONFIG,
            "<n>[,<t>]",
            "Enable {1=basic|2=full} statistics (<t> for tester)",
        ),
        off("parse-ext", Flag, |_, v| {
            off_only(v, "aspif extensions are read as aspif")
        })
        .neg(),
        off("parse-maxsat", Flag, |_, v| {
            off_only(v, "DIMACS input is not read")
        })
        .neg(),
        // Clasp.Context Options
        o("share", Required, |_, v| {
            b::parallel_only(v, |t| {
                t.word(&["auto", "problem", "learnt", "all"]).map(drop)
            })
        })
        .neg()
        .help(
            1,
            CONTEXT,
            "<arg>",
            "Configure physical sharing of constraints [auto]\n\
            <arg>: {auto|problem|learnt|all}\n  \
            (no effect: each thread keeps its own copy of the problem)",
        ),
        no("learn-explicit", Flag, |_, _| {
            refuse("learning always uses aspire's implication graph")
        }),
        off("sat-prepro", Implicit("2"), |_, v| {
            off_only(v, "there is no SatELite-like preprocessing")
        })
        .neg(),
        // Clasp.ASP Options
        off("trans-ext", Required, |_, v| {
            off_only(v, "extended rules are kept native")
        })
        .neg(),
        off("eq", Required, |_, v| {
            off_only(v, "there is no equivalence preprocessing")
        }),
        off("backprop", Flag, |_, v| {
            off_only(v, "there is no backpropagation in preprocessing")
        })
        .neg(),
        no("supp-models", Flag, |_, _| {
            refuse("supported-model semantics is not implemented")
        }),
        no("no-ufs-check", Flag, |_, _| {
            refuse("the unfounded-set check is always on")
        }),
        no("no-gamma", Flag, |_, _| {
            refuse("disjunctions are always completed")
        }),
        no("eq-dfs", Flag, |_, _| {
            refuse("there is no equivalence preprocessing")
        }),
        no("dlp-old-map", Flag, |_, _| {
            refuse("disjunctions have one mapping")
        }),
        // Clasp.Solving Options
        no("solve-limit", Required, |_, _| {
            refuse("conflict and restart limits are not implemented")
        }),
        a("parallel-mode", 't', Required, b::parallel_mode)
            .support(Mapped)
            .help(
                0,
                SOLVING,
                "<arg>",
                "Run parallel search with given number of threads\n\
                <arg>: <n {1..64}>[,<mode {compete|split}>]\n  \
                compete: <n> differently configured solvers race (split runs\n  \
                as compete); see docs/cli.md for what runs in parallel",
            ),
        o("global-restarts", Required, |_, v| {
            b::parallel_only(v, |t| {
                t.uint().filter(|&n| n > 0)?;
                Some(())
            })
        })
        .help(
            1,
            SOLVING,
            "<X>",
            "Configure global restart policy\n  \
            (no effect: aspire's threads restart on their own)",
        ),
        o("distribute", Required, |_, v| {
            b::parallel_only(v, |t| {
                t.word(&["all", "short", "conflict", "loop"])?;
                if t.peek().is_some_and(|c| c.is_ascii_alphabetic()) {
                    t.word(&["global", "local"])?;
                }
                if let Some(lbd) = t.opt_uint()? {
                    (lbd <= 127).then_some(())?;
                }
                t.opt_uint()?;
                Some(())
            })
        })
        .neg()
        .help(
            1,
            SOLVING,
            "<arg>",
            "Configure nogood distribution [conflict,global,4]\n  \
            (no effect: threads racing for one answer set always send\n  \
            learnt clauses of glue 4 or less)",
        ),
        o("integrate", Required, |_, v| {
            b::parallel_only(v, |t| {
                t.word(&["all", "gp", "unsat", "active"])?;
                t.opt_uint()?;
                t.opt_word(&["all", "ring", "cube", "cubex"])?;
                Some(())
            })
        })
        .help(
            1,
            SOLVING,
            "<arg>",
            "Configure nogood integration [gp]\n  \
            (no effect: a thread adds what it received at its next restart)",
        ),
        a("enum-mode", 'e', Required, b::enum_mode)
            .support(Mapped)
            .help(
                0,
                SOLVING,
                "<arg>",
                "Configure enumeration algorithm [auto]\n\
                <arg>: {bt|record|brave|cautious|auto}\n  \
                bt|record|auto: backtrack decision literals from solutions\n  \
                brave   : Compute brave consequences (union of models)\n  \
                cautious: Compute cautious consequences (intersection of models)",
            ),
        o("project", Implicit("auto,3"), b::project).neg().help(
            0,
            SOLVING,
            "<arg>",
            "Enable projective solution enumeration\n\
                <arg>: {show|project|auto}[,<bt {0..3}>] (Implicit: auto,3)\n  \
                Project to atoms in show or project directives, or\n  \
                select depending on the existence of a project directive\n\
                <bt> : accepted; aspire's projective enumeration has its own backtracking",
        ),
        a("models", 'n', Required, b::models).help(
            0,
            SOLVING,
            "<n>",
            "Compute at most <n> models (0 for all)",
        ),
        o("opt-mode", Required, b::opt_mode).help(
            0,
            SOLVING,
            "<arg>",
            "Configure optimization algorithm\n\
                <arg>: <mode {opt|enum|optN|ignore}>[,<bound>...]\n  \
                opt   : Find optimal model\n  \
                enum  : Find models with costs <= <bound>\n  \
                optN  : Find optimum, then enumerate optimal models\n  \
                ignore: Ignore optimize statements\n\
                <bound> : Set initial bound for objective function(s)",
        ),
        no("opt-stop", Required, |_, _| {
            refuse("stopping at a cost bound is not implemented")
        }),
        // Clasp.Search Options
        o("opt-strategy", Required, |a, v| {
            s::opt_strategy(&mut a.search, v)
        })
        .support(Mapped)
        .help(
            1,
            SEARCH,
            "<arg>",
            "Configure optimization strategy [usc]\n\
                <arg>: {bb|usc}[,<tactics>]\n  \
                bb : Model-guided optimization (bb,lin)\n  \
                usc: Core-guided optimization: OLL with stratification (usc,oll,stratify)",
        ),
        no("opt-usc-shrink", Required, |a, v| {
            s::opt_usc_shrink(&mut a.search, v)
        }),
        off("opt-heuristic", Required, |_, v| {
            off_only(v, "there are no optimization heuristics")
        }),
        off("restart-on-model", Flag, |_, v| {
            off_only(v, "a model does not force a restart")
        })
        .neg(),
        off("lookahead", Implicit("atom"), |_, v| {
            off_only(v, "there is no failed-literal detection")
        })
        .neg(),
        o("heuristic", Required, |a, v| s::heuristic(&mut a.search, v))
            .support(Mapped)
            .help(
                1,
                SEARCH,
                "<heu>",
                "Configure decision heuristic\n\
                <heu>: {Vsids|Domain}[,<n>]\n  \
                Vsids  : EVSIDS (Use 1.0/0.<n> as decay factor  [95])\n  \
                Domain : EVSIDS modified by #heuristic directives and --dom-mod",
            ),
        off("init-moms", Flag, |_, v| {
            off_only(v, "activities start at zero")
        })
        .neg(),
        o("score-res", Required, |a, v| s::score_res(&mut a.search, v))
            .support(Mapped)
            .help(
                2,
                SEARCH,
                "<score>",
                "Resolution score {auto|min|set} [set]",
            ),
        off("score-other", Required, |_, v| {
            if v.eq_ignore_ascii_case("auto") {
                Ok(())
            } else {
                off_only(v, "only conflict lemmas are scored")
            }
        }),
        o("sign-def", Required, |a, v| s::sign_def(&mut a.search, v))
            .support(Mapped)
            .help(1, SEARCH, "<sign>", "Default sign: {asp}"),
        o("sign-fix", Flag, |a, v| s::sign_fix(&mut a.search, v))
            .neg()
            .support(Mapped)
            .help(
                2,
                SEARCH,
                "",
                "Disable sign heuristics and use default signs only",
            ),
        off("berk-huang", Flag, |_, v| {
            off_only(v, "there is no Berkmin heuristic")
        })
        .neg(),
        off("vsids-acids", Flag, |_, v| {
            off_only(v, "Vsids bumps by the exponential scheme")
        })
        .neg(),
        off("vsids-progress", Required, |_, v| {
            off_only(v, "the decay factor is fixed")
        }),
        off("nant", Flag, |_, v| {
            off_only(v, "there is no negative-antecedent preference")
        })
        .neg(),
        o("dom-mod", Required, |a, v| s::dom_mod(&mut a.search, v)).help(
            1,
            SEARCH,
            "<arg>",
            "Default modification for domain heuristic\n\
                (no|<mod>[,<pick>])\n  \
                <mod>  : Modifier {level|pos|true|neg|false|init|factor}\n  \
                <pick> : Apply <mod> to (all | <list {scc|hcc|disj|opt|show}>) atoms",
        ),
        o("save-progress", Implicit("1"), |a, v| {
            s::save_progress(&mut a.search, v)
        })
        .support(Mapped)
        .help(
            1,
            SEARCH,
            "<n>",
            "Use RSat-like progress saving on backjumps > <n> [160]",
        ),
        no("init-watches", Required, |_, _| {
            refuse("watches are initialised on the first literals")
        }),
        no("update-mode", Required, |_, _| {
            refuse("there are no messages to process")
        }),
        no("acyc-prop", Implicit("1"), |_, _| {
            refuse("acyclicity propagation has one mode")
        }),
        o("seed", Required, |a, v| s::seed(&mut a.search, v)).help(
            1,
            SEARCH,
            "<n>",
            "Set random number generator's seed to <n>",
        ),
        off("partial-check", Implicit("50"), |_, v| {
            off_only(v, "stability is always checked in full")
        }),
        no("sign-def-disj", Required, |_, _| {
            refuse("disjunctions have no default sign of their own")
        }),
        o("rand-freq", Required, |a, v| s::rand_freq(&mut a.search, v))
            .neg()
            .help(
                1,
                SEARCH,
                "<p>",
                "Make random decisions with probability <p>",
            ),
        off("rand-prob", Required, |_, v| {
            off_only(v, "there are no random searches")
        }),
        // Clasp.Lookback Options
        no("no-lookback", Flag, |_, _| refuse("aspire always learns")),
        off("forget-on-step", Required, |_, v| {
            off_only(v, "nothing is forgotten between steps")
        }),
        o("strengthen", Required, |a, v| {
            s::strengthen(&mut a.search, v)
        })
        .neg()
        .support(Mapped)
        .help(
            1,
            LOOKBACK,
            "<X>",
            "Use MiniSAT-like conflict nogood strengthening\n\
                <X>: recursive[,all][,yes] | no",
        ),
        off("otfs", Implicit("1"), |_, v| {
            off_only(v, "there is no on-the-fly subsumption")
        }),
        off("update-lbd", Required, |_, v| {
            off_only(v, "the LBD of a lemma is fixed when it is learnt")
        })
        .neg(),
        no("update-act", Flag, |_, _| {
            refuse("activities are not bumped by LBD")
        }),
        off("reverse-arcs", Implicit("1"), |_, v| {
            off_only(v, "there is no inverse-arc learning")
        }),
        off("contraction", Required, |_, v| {
            off_only(v, "long lemmas are not contracted")
        })
        .neg(),
        no("loops", Required, |_, _| {
            refuse("loop nogoods have one form")
        }),
        a("restarts", 'r', Required, |a, v| {
            s::restarts(&mut a.search, v)
        })
        .neg()
        .support(Mapped)
        .help(
            1,
            LOOKBACK,
            "<sched>",
            "Configure restart policy\n\
                <sched>: L,<n> | D,<n>,<K> | no\n  \
                L,<n>    : Run Luby et al.'s sequence with unit length <n> [L,100]\n  \
                D,<n>,<K>: Dynamic restarts: glucose-style, fast moving average\n             \
                over about <n> conflicts, restart if fastAvg * <K> > slowAvg\n  \
                no|0     : Disable restarts",
        ),
        off("reset-restarts", Required, |_, v| {
            off_only(v, "the restart sequence continues after a model")
        }),
        off("local-restarts", Flag, |_, v| {
            off_only(v, "restarts are global")
        })
        .neg(),
        off("counter-restarts", Required, |_, v| {
            off_only(v, "there are no counter implication restarts")
        }),
        off("block-restarts", Required, |_, v| {
            off_only(v, "restarts are not blocked")
        }),
        off("shuffle", Required, |_, v| {
            off_only(v, "the problem is not shuffled")
        })
        .neg(),
        a("deletion", 'd', Required, |a, v| {
            s::deletion(&mut a.search, v)
        })
        .neg()
        .support(Mapped)
        .help(
            1,
            LOOKBACK,
            "<arg>",
            "Configure deletion algorithm [basic,50,lbd]\n\
                <arg>: <algo>[,<n {1..100}>][,lbd]\n  \
                <algo>: {basic|sort|ipSort|ipHeap}: aspire's (sort by LBD)\n  \
                <n>   : Delete at most <n>% of nogoods on reduction\n\
                no    : Disable nogood deletion",
        ),
        off("del-grow", Required, |_, v| {
            off_only(v, "there is no size-based deletion policy")
        })
        .neg(),
        o("del-cfl", Required, |a, v| s::del_cfl(&mut a.search, v))
            .neg()
            .support(Mapped)
            .help(
                1,
                LOOKBACK,
                "<sched>",
                "Configure conflict-based deletion policy\n\
                <sched>: +,<n>,<m>: reduce after <n>+(<m>*i) conflicts [+,1000,50]",
            ),
        no("del-init", Required, |_, _| {
            refuse("the first reduction is scheduled by --del-cfl")
        }),
        off("del-estimate", Implicit("1"), |_, v| {
            off_only(v, "limits do not use a complexity estimate")
        }),
        off("del-max", Required, |_, v| {
            off_only(v, "there is no limit on kept lemmas")
        })
        .neg(),
        o("del-glue", Required, |a, v| s::del_glue(&mut a.search, v))
            .support(Mapped)
            .help(
                1,
                LOOKBACK,
                "<arg>",
                "Configure glue clause handling\n\
                <arg>: <n {0..15}>[,0]: Do not delete nogoods with LBD <= <n> [2]",
            ),
        off("del-on-restart", Required, |_, v| {
            off_only(v, "restarts do not delete lemmas")
        }),
        // Gringo Options
        o("text", Flag, b::text).help(0, GRINGO, "", "Print plain text format"),
        a("const", 'c', Required, b::constant).many().help(
            0,
            GRINGO,
            "<id>=<term>",
            "Replace term occurrences of <id> with <term>",
        ),
        a("output", 'o', Required, b::output).help(
            1,
            GRINGO,
            "<arg>",
            "Choose output format:\n  \
                intermediate: print intermediate format\n  \
                text        : print plain text format",
        ),
        off("output-debug", Required, |_, v| {
            if v.eq_ignore_ascii_case("none") {
                Ok(())
            } else {
                refuse("there is no debug output of rules")
            }
        }),
        a("warn", 'W', Required, b::warn).many().help(
            1,
            GRINGO,
            "<warn>",
            "Enable/disable warnings:\n  \
                none                    : disable all warnings\n  \
                all                     : enable all warnings\n  \
                [no-]atom-undefined     : a :- b.\n  \
                [no-]file-included      : #include \"a.lp\". #include \"a.lp\".\n  \
                [no-]operation-undefined: p(1/0).\n  \
                [no-]global-variable    : :- #count { X } = 1, X = 1.\n  \
                [no-]other              : uncategorized warnings",
        ),
        no("rewrite-minimize", Flag, |_, _| {
            refuse("minimize statements are kept")
        }),
        off("preserve-facts", Required, |_, v| {
            if v.eq_ignore_ascii_case("none") {
                Ok(())
            } else {
                refuse("facts are not preserved in the output")
            }
        }),
        no("reify-sccs", Flag, |_, _| {
            refuse("reified output is not implemented")
        }),
        no("reify-steps", Flag, |_, _| {
            refuse("reified output is not implemented")
        }),
        no("show-preds", Required, |_, _| {
            refuse("use #show in the program")
        }),
        o("single-shot", Flag, |_, v| s::flag(v).map(drop)).help(
            1,
            GRINGO,
            "",
            "Force single-shot solving mode",
        ),
        // Basic Options
        a("help", 'h', Implicit("1"), b::help).help(
            0,
            BASIC,
            "<n>",
            "Print {1=basic|2=more|3=full} help and exit",
        ),
        a("version", 'v', Flag, b::version).help(
            0,
            BASIC,
            "",
            "Print version information and exit",
        ),
        a("verbose", 'V', Implicit("-1"), b::verbose).help(
            0,
            BASIC,
            "<n>",
            "Set verbosity level to <n>",
        ),
        o("time-limit", Required, b::time_limit).help(
            0,
            BASIC,
            "<n>",
            "Set time limit to <n> seconds (0=no limit)",
        ),
        o("fast-exit", Flag, |_, v| s::flag(v).map(drop)).help(
            1,
            BASIC,
            "",
            "Force fast exit (do not call dtors)",
        ),
        no("print-portfolio", Flag, |_, _| {
            refuse("there is no solver portfolio")
        }),
        a("quiet", 'q', Implicit("2,2,2"), b::quiet).help(
            0,
            BASIC,
            "<levels>",
            "Configure printing of models, costs, and calls\n\
                <levels>: <mod>[,<cost>][,<call>]\n  \
                <mod> : print {0=all|1=last|2=no} models\n  \
                <cost>: print {0=all|1=last|2=no} optimize values [<mod>]\n  \
                <call>: print {0=all|1=last|2=no} call steps      [2]",
        ),
        no("pre", Implicit("aspif"), |_, _| {
            refuse("use --mode=gringo for the ground program")
        }),
        o("outf", Required, b::outf).help(
            1,
            BASIC,
            "<n>",
            "Use {0=default|1=competition|2=JSON|3=no} output",
        ),
        no("out-atomf", Required, |_, _| {
            refuse("atoms are printed as they are")
        }),
        o("out-ifs", Required, b::out_ifs).help(2, BASIC, "<arg>", "Set internal field separator"),
        o("out-hide-aux", Flag, b::out_hide_aux).help(
            1,
            BASIC,
            "",
            "Hide auxiliary atoms in answers",
        ),
        no("lemma-in", Required, |_, _| refuse("lemmas are not read")),
        no("lemma-out", Required, |_, _| {
            refuse("lemmas are not logged")
        }),
        no("lemma-out-lbd", Required, |_, _| {
            refuse("lemmas are not logged")
        }),
        no("lemma-out-max", Required, |_, _| {
            refuse("lemmas are not logged")
        }),
        no("lemma-out-dom", Required, |_, _| {
            refuse("lemmas are not logged")
        }),
        no("lemma-out-txt", Flag, |_, _| {
            refuse("lemmas are not logged")
        }),
        no("hcc-out", Required, |_, _| {
            refuse("non-HCF components are not written")
        }),
        a("file", 'f', Required, b::file).many(),
        no("compute", Required, |_, _| {
            refuse("use an integrity constraint in the program")
        }),
        o("mode", Required, b::mode).help(
            0,
            BASIC,
            "<arg>",
            "Run in {clingo|clasp|gringo|parse} mode\n  \
            parse: (aspire) parse only and print the program",
        ),
        o("number", Required, b::models).key("models"),
        no("opt-sat", Flag, |_, _| refuse("MaxSAT input is not read")),
        // aspire's own
        o("verify", Flag, b::verify).support(Ours).help(
            0,
            OURS,
            "",
            "Check every printed model with the independent checker",
        ),
        o("cr-mode", Required, b::cr_mode).support(Ours).help(
            0,
            OURS,
            "<m>",
            "Semantics of CR-rules [card]\n\
                <m>: {card|subset}\n  \
                card  : as few applications as possible\n  \
                subset: set-inclusion minimal applications (crmodels)",
        ),
    ],
    positional: b::positional,
};

/// `aspire al`.
pub(crate) const AL: Table<AlArgs> = Table {
    context: "<aspire al>",
    options: &[
        Spec::new("warn", Some('W'), Required, b::al_warn).many(),
        Spec::new("help", Some('h'), Flag, b::al_help),
        Spec::new("file", None, Required, b::al_file).many(),
    ],
    positional: |_| "file",
};

/// `aspire agent run`.
pub(crate) const AGENT: Table<AgentArgs> = Table {
    context: "<aspire agent>",
    options: &[
        Spec::new("json", None, Flag, b::agent_json),
        Spec::new("stats", Some('s'), Flag, b::agent_stats),
        Spec::new("trace", None, Flag, b::agent_trace),
        Spec::new("controller", None, Required, b::agent_controller),
        Spec::new("help", Some('h'), Flag, b::agent_help),
        Spec::new("path", None, Required, b::agent_path).many(),
    ],
    positional: |_| "path",
};

/// `aspire agent trials`.
pub(crate) const TRIALS: Table<TrialsArgs> = Table {
    context: "<aspire agent trials>",
    options: &[
        Spec::new("csv", None, Required, b::trials_csv),
        Spec::new("svg", None, Required, b::trials_svg),
        Spec::new("jobs", Some('j'), Required, b::trials_jobs),
        Spec::new("help", Some('h'), Flag, b::trials_help),
        Spec::new("spec", None, Required, b::trials_spec).many(),
    ],
    positional: |_| "spec",
};
