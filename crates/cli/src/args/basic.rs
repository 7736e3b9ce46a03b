//! The values of clingo's basic, gringo and solving options (the search options are in
//! `search.rs`), each checked as clingo checks it.

use super::value::{Tokens, int_prefix, is_off};
use super::{
    AgentArgs, AlArgs, Args, Bad, CrMode, EnumMode, Mode, OptMode, Outf, ProjectMode, TrialsArgs,
};
use super::{Warnings, clasp};

/// A whole value read by `f`, or invalid.
fn whole<T>(v: &str, f: impl FnOnce(&mut Tokens<'_>) -> Option<T>) -> Result<T, Bad> {
    let mut t = Tokens::new(v);
    let x = f(&mut t).ok_or(Bad::Invalid)?;
    t.done().ok_or(Bad::Invalid)?;
    Ok(x)
}

/// A refusal with its reason.
pub(crate) fn refuse(why: &str) -> Result<(), Bad> {
    Err(Bad::Refused(why.to_string()))
}

/// Accepts the off value only (aspire's behaviour anyway).
pub(crate) fn off_only(v: &str, why: &str) -> Result<(), Bad> {
    if is_off(v) { Ok(()) } else { refuse(why) }
}

/// Whether a positional argument is the number of models (clingo: an integer) or a file.
pub(crate) fn positional(arg: &str) -> &'static str {
    match int_prefix(arg) {
        Some((_, n)) if n == arg.len() => "number",
        _ => "file",
    }
}

pub(crate) fn file(a: &mut Args, v: &str) -> Result<(), Bad> {
    a.files.push(v.to_string());
    Ok(())
}

/// `-n`, `--models`, and the positional number: a signed number, negative for the
/// default.
pub(crate) fn models(a: &mut Args, v: &str) -> Result<(), Bad> {
    let n = whole(v, |t| t.int())?;
    a.models = u64::try_from(n).ok();
    Ok(())
}

pub(crate) fn constant(a: &mut Args, v: &str) -> Result<(), Bad> {
    a.consts.push(v.to_string());
    Ok(())
}

pub(crate) fn mode(a: &mut Args, v: &str) -> Result<(), Bad> {
    a.mode = match whole(v, |t| t.word(&["clingo", "clasp", "gringo", "parse"]))? {
        0 => Mode::Clingo,
        1 => Mode::Clasp,
        2 => Mode::Gringo,
        _ => Mode::Parse,
    };
    Ok(())
}

pub(crate) fn text(a: &mut Args, v: &str) -> Result<(), Bad> {
    a.text = clasp::flag(v)?;
    Ok(())
}

pub(crate) fn output(a: &mut Args, v: &str) -> Result<(), Bad> {
    match whole(v, |t| t.word(&["intermediate", "text", "reify", "smodels"]))? {
        0 => a.text = false,
        1 => a.text = true,
        2 => return refuse("reified output is not implemented"),
        _ => return refuse("smodels output is not implemented (aspif is: --output=intermediate)"),
    }
    Ok(())
}

pub(crate) fn warn(a: &mut Args, v: &str) -> Result<(), Bad> {
    let w = &mut a.warnings;
    let (on, key) = match v.strip_prefix("no-") {
        Some(k) => (false, k),
        None => (true, v),
    };
    match key {
        "none" if on => *w = Warnings::NONE,
        "all" if on => *w = Warnings::ALL,
        "atom-undefined" => w.atom_undefined = on,
        "file-included" => w.file_included = on,
        "operation-undefined" => w.operation_undefined = on,
        "variable-unbounded" => w.variable_unbounded = on,
        "global-variable" => w.global_variable = on,
        "other" => w.other = on,
        _ => return Err(Bad::Invalid),
    }
    Ok(())
}

pub(crate) fn outf(a: &mut Args, v: &str) -> Result<(), Bad> {
    // clasp stores any integer; the formats it knows are 1 to 3, the rest print text.
    a.outf = match whole(v, |t| t.int())? {
        1 => Outf::Competition,
        2 => Outf::Json,
        3 => Outf::None,
        _ => Outf::Text,
    };
    Ok(())
}

pub(crate) fn stats(a: &mut Args, v: &str) -> Result<(), Bad> {
    if is_off(v) {
        a.stats = 0;
        return Ok(());
    }
    let (s, _tester) = whole(v, |t| Some((t.uint()?, t.opt_uint()?)))?;
    if s == 0 {
        return Err(Bad::Invalid);
    }
    a.stats = s.min(2) as u8;
    Ok(())
}

pub(crate) fn time_limit(a: &mut Args, v: &str) -> Result<(), Bad> {
    let n = whole(v, |t| t.int().filter(|&n| i32::try_from(n).is_ok()))?;
    a.time_limit = u64::try_from(n).ok().filter(|&n| n > 0);
    Ok(())
}

pub(crate) fn verbose(a: &mut Args, v: &str) -> Result<(), Bad> {
    a.verbose = whole(v, |t| t.uint())? as u32;
    Ok(())
}

pub(crate) fn quiet(a: &mut Args, v: &str) -> Result<(), Bad> {
    let mut t = Tokens::new(v);
    let mut levels = Vec::new();
    while !t.is_empty() && levels.len() < 3 {
        levels.push(t.uint().ok_or(Bad::Invalid)?);
    }
    t.done().ok_or(Bad::Invalid)?;
    if levels.is_empty() {
        return Err(Bad::Invalid);
    }
    for (i, l) in levels.into_iter().enumerate() {
        a.quiet[i] = Some(l.min(255) as u8);
    }
    Ok(())
}

pub(crate) fn help(a: &mut Args, v: &str) -> Result<(), Bad> {
    a.help = Some(whole(v, |t| t.uint().filter(|n| (1..=3).contains(n)))? as u8);
    Ok(())
}

pub(crate) fn version(a: &mut Args, v: &str) -> Result<(), Bad> {
    a.version = clasp::flag(v)?;
    Ok(())
}

pub(crate) fn opt_mode(a: &mut Args, v: &str) -> Result<(), Bad> {
    let mut t = Tokens::new(v);
    a.opt_mode = match t
        .word(&["opt", "enum", "optN", "ignore"])
        .ok_or(Bad::Invalid)?
    {
        0 => OptMode::Opt,
        1 => OptMode::Enum,
        2 => OptMode::OptN,
        _ => OptMode::Ignore,
    };
    a.opt_bounds.clear();
    while !t.is_empty() {
        a.opt_bounds.push(t.int().ok_or(Bad::Invalid)?);
    }
    Ok(())
}

pub(crate) fn enum_mode(a: &mut Args, v: &str) -> Result<(), Bad> {
    const KEYS: [&str; 8] = [
        "bt", "record", "domRec", "brave", "cautious", "query", "auto", "user",
    ];
    let i = whole(v, |t| t.word(&KEYS))?;
    a.enum_mode = match i {
        3 => EnumMode::Brave,
        4 => EnumMode::Cautious,
        5 => return refuse("the query enumeration mode is not implemented"),
        7 => return refuse("user-defined enumeration needs clingo's API"),
        _ => EnumMode::Models,
    };
    // `domRec` needs the domain heuristic; the run decides (clingo warns without it).
    a.dom_rec = i == 2;
    Ok(())
}

pub(crate) fn project(a: &mut Args, v: &str) -> Result<(), Bad> {
    if is_off(v) {
        a.project = None;
        return Ok(());
    }
    let (mode, bt) = whole(v, |t| {
        Some((t.word(&["show", "project", "auto"])?, t.opt_uint()?))
    })?;
    if bt.is_some_and(|b| b > 3) {
        return Err(Bad::Invalid);
    }
    a.project = Some(match mode {
        0 => ProjectMode::Show,
        1 => ProjectMode::Project,
        _ => ProjectMode::Auto,
    });
    Ok(())
}

pub(crate) fn parallel_mode(a: &mut Args, v: &str) -> Result<(), Bad> {
    let (n, _mode) = whole(v, |t| Some((t.uint()?, t.opt_word(&["compete", "split"])?)))?;
    if !(1..=64).contains(&n) {
        return Err(Bad::Invalid);
    }
    a.threads = n as u32;
    Ok(())
}

/// `--share`, `--distribute`, `--integrate`, `--global-restarts`: they configure how
/// parallel solvers cooperate; aspire's portfolio threads share by fixed policies
/// (`aspire-solve`'s `exchange` and `bound`), which these do not change. The value is
/// checked as clingo checks it.
pub(crate) fn parallel_only(
    v: &str,
    check: impl FnOnce(&mut Tokens<'_>) -> Option<()>,
) -> Result<(), Bad> {
    if is_off(v) {
        return Ok(());
    }
    whole(v, check)
}

pub(crate) fn out_ifs(a: &mut Args, v: &str) -> Result<(), Bad> {
    let b = v.as_bytes();
    a.ifs = match b {
        [c] => *c as char,
        [b'\\', b't'] => '\t',
        [b'\\', b'n'] => '\n',
        [b'\\', b'v'] => '\u{b}',
        [b'\\', b'\\'] => '\\',
        _ => return Err(Bad::Invalid),
    };
    Ok(())
}

pub(crate) fn out_hide_aux(a: &mut Args, v: &str) -> Result<(), Bad> {
    a.hide_aux = clasp::flag(v)?;
    Ok(())
}

pub(crate) fn verify(a: &mut Args, v: &str) -> Result<(), Bad> {
    a.verify = clasp::flag(v)?;
    Ok(())
}

pub(crate) fn cr_mode(a: &mut Args, v: &str) -> Result<(), Bad> {
    a.cr_mode = match whole(v, |t| t.word(&["card", "cardinality", "subset"]))? {
        2 => CrMode::Subset,
        _ => CrMode::Card,
    };
    Ok(())
}

pub(crate) fn al_file(a: &mut AlArgs, v: &str) -> Result<(), Bad> {
    a.files.push(v.to_string());
    Ok(())
}

pub(crate) fn al_warn(a: &mut AlArgs, v: &str) -> Result<(), Bad> {
    let mut args = Args {
        warnings: a.warnings,
        ..Args::default()
    };
    warn(&mut args, v)?;
    a.warnings = args.warnings;
    Ok(())
}

pub(crate) fn al_help(a: &mut AlArgs, v: &str) -> Result<(), Bad> {
    a.help = clasp::flag(v)?;
    Ok(())
}

pub(crate) fn agent_path(a: &mut AgentArgs, v: &str) -> Result<(), Bad> {
    a.paths.push(v.to_string());
    Ok(())
}

pub(crate) fn agent_json(a: &mut AgentArgs, v: &str) -> Result<(), Bad> {
    a.json = clasp::flag(v)?;
    Ok(())
}

pub(crate) fn agent_stats(a: &mut AgentArgs, v: &str) -> Result<(), Bad> {
    a.stats = clasp::flag(v)?;
    Ok(())
}

pub(crate) fn agent_trace(a: &mut AgentArgs, v: &str) -> Result<(), Bad> {
    a.trace = clasp::flag(v)?;
    Ok(())
}

pub(crate) fn agent_controller(a: &mut AgentArgs, v: &str) -> Result<(), Bad> {
    a.controller = Some(aspire_agent::Controller::from_name(v).ok_or(Bad::Invalid)?);
    Ok(())
}

pub(crate) fn agent_help(a: &mut AgentArgs, v: &str) -> Result<(), Bad> {
    a.help = clasp::flag(v)?;
    Ok(())
}

pub(crate) fn trials_spec(a: &mut TrialsArgs, v: &str) -> Result<(), Bad> {
    a.spec.push(v.to_string());
    Ok(())
}

pub(crate) fn trials_csv(a: &mut TrialsArgs, v: &str) -> Result<(), Bad> {
    a.csv = Some(v.to_string());
    Ok(())
}

pub(crate) fn trials_svg(a: &mut TrialsArgs, v: &str) -> Result<(), Bad> {
    a.svg = Some(v.to_string());
    Ok(())
}

pub(crate) fn trials_jobs(a: &mut TrialsArgs, v: &str) -> Result<(), Bad> {
    a.jobs = v.parse().map_err(|_| Bad::Invalid)?;
    Ok(())
}

pub(crate) fn trials_help(a: &mut TrialsArgs, v: &str) -> Result<(), Bad> {
    a.help = clasp::flag(v)?;
    Ok(())
}
