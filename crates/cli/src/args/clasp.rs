//! clasp's search options read as clasp reads them: each value is checked against
//! clasp's grammar (`clasp_cli_options.inl`; an invalid one is clingo's "invalid value"
//! error), then stored as the `Search` setting that means the same, or refused when
//! aspire has none (see `search.rs` for the mapping onto aspire's solver).

use super::search::{Deletion, Heuristic, Preset, Restarts, Search};
use super::value::{Tokens, is_off};
use super::{Bad, OptStrategy};

fn refused(why: &str) -> Bad {
    Bad::Refused(why.to_string())
}

/// `--configuration=<preset>|<file>`.
pub(crate) fn configuration(s: &mut Search, v: &str) -> Result<(), Bad> {
    const KEYS: [&str; 8] = [
        "auto", "frumpy", "jumpy", "tweety", "handy", "crafty", "trendy", "many",
    ];
    const PRESETS: [Preset; 8] = [
        Preset::Auto,
        Preset::Frumpy,
        Preset::Jumpy,
        Preset::Tweety,
        Preset::Handy,
        Preset::Crafty,
        Preset::Trendy,
        Preset::Many,
    ];
    if let Some(i) = KEYS.iter().position(|k| k.eq_ignore_ascii_case(v)) {
        s.preset = PRESETS[i];
        return Ok(());
    }
    if std::fs::File::open(v).is_err() {
        return Err(Bad::Message(format!("Could not open config file '{v}'")));
    }
    Err(refused("configuration files are not read"))
}

/// `--heuristic=<heu>[,<n>]`.
pub(crate) fn heuristic(s: &mut Search, v: &str) -> Result<(), Bad> {
    const KEYS: [&str; 7] = ["berkmin", "vmtf", "vsids", "domain", "unit", "auto", "none"];
    let mut t = Tokens::new(v);
    let h = t.word(&KEYS).ok_or(Bad::Invalid)?;
    let n = t.opt_uint().ok_or(Bad::Invalid)?;
    t.done().ok_or(Bad::Invalid)?;
    // clasp: only the lookback heuristics (not Unit, None) take a parameter.
    if matches!(h, 4 | 6) && n.is_some_and(|n| n != 0) {
        return Err(Bad::Invalid);
    }
    s.heuristic = Some(match h {
        2 => Heuristic::Vsids(n.filter(|&n| n > 0).map(clasp_decay)),
        3 => Heuristic::Domain,
        5 => Heuristic::Vsids(None),
        _ => {
            return Err(refused(
                "aspire decides with Vsids (EVSIDS) or Domain (EVSIDS with #heuristic)",
            ));
        }
    });
    Ok(())
}

/// `--dom-mod=no|<mod>[,<pick>]`: the modifier as a keyword or its number (1..7), then
/// either a number (the bit set of picks, below 32) or a list of pick keywords.
pub(crate) fn dom_mod(s: &mut Search, v: &str) -> Result<(), Bad> {
    use aspire_solve::{AtomPick, DefaultModifier as M};
    if is_off(v) {
        s.dom_mod = Some(None);
        return Ok(());
    }
    const MODS: [&str; 7] = ["level", "pos", "true", "neg", "false", "init", "factor"];
    const ALL: [M; 7] = [
        M::Level,
        M::Pos,
        M::True,
        M::Neg,
        M::False,
        M::Init,
        M::Factor,
    ];
    const PICKS: [&str; 6] = ["all", "scc", "hcc", "disj", "opt", "show"];
    let mut t = Tokens::new(v);
    let m = if t.peek().is_some_and(|c| c >= 'A') {
        t.word(&MODS).ok_or(Bad::Invalid)?
    } else {
        let n = t
            .uint()
            .filter(|n| (1..8).contains(n))
            .ok_or(Bad::Invalid)?;
        n as usize - 1
    };
    // The bits of clasp's `DomPref`: scc 1, hcc 2, disj 4, opt 8, show 16 (all is 0).
    let mut bits = 0u64;
    if t.peek().is_some_and(|c| c.is_ascii_digit()) {
        bits = t.uint().filter(|&n| n < 32).ok_or(Bad::Invalid)?;
    } else {
        while !t.is_empty() {
            let k = t.word(&PICKS).ok_or(Bad::Invalid)?;
            if k > 0 {
                bits |= 1 << (k - 1);
            }
        }
    }
    t.done().ok_or(Bad::Invalid)?;
    let pick = AtomPick {
        scc: bits & 1 != 0,
        hcc: bits & 2 != 0,
        disj: bits & 4 != 0,
        opt: bits & 8 != 0,
        show: bits & 16 != 0,
    };
    s.dom_mod = Some(Some((ALL[m], pick)));
    Ok(())
}

/// clasp's `initDecay`: the number read as `0.<n>` (92 → 0.92, 5 → 0.5, 999 → 0.999).
fn clasp_decay(n: u64) -> f64 {
    let mut m = n as f64;
    while m > 1.0 {
        m /= 10.0;
    }
    m
}

/// `--restarts=<sched>|no`.
pub(crate) fn restarts(s: &mut Search, v: &str) -> Result<(), Bad> {
    if is_off(v) {
        s.restarts = Some(Restarts::Never);
        return Ok(());
    }
    let (kind, rest) = v.split_once(',').ok_or(Bad::Invalid)?;
    let mut t = Tokens::new(rest);
    let dynamic = kind.eq_ignore_ascii_case("d");
    let base = t.uint().ok_or(Bad::Invalid)?;
    if base == 0 {
        return Err(Bad::Invalid);
    }
    let sched = match kind.to_ascii_lowercase().as_str() {
        "f" | "fixed" => {
            t.done().ok_or(Bad::Invalid)?;
            return Err(refused("aspire restarts by Luby's sequence or dynamically"));
        }
        "l" | "luby" => {
            let lim = t.opt_uint().ok_or(Bad::Invalid)?;
            t.done().ok_or(Bad::Invalid)?;
            if lim.is_some_and(|l| l > 0) {
                return Err(refused(
                    "a repeat limit of Luby's sequence is not implemented",
                ));
            }
            Restarts::Luby(base)
        }
        "+" | "add" | "x" | "*" => {
            let grow = if matches!(kind, "x" | "*") {
                t.float().filter(|&f| f >= 1.0).map(|_| ())
            } else {
                t.uint().map(|_| ())
            };
            grow.ok_or(Bad::Invalid)?;
            t.opt_uint().ok_or(Bad::Invalid)?;
            t.done().ok_or(Bad::Invalid)?;
            return Err(refused("aspire restarts by Luby's sequence or dynamically"));
        }
        _ if dynamic => {
            let k = t.float().filter(|&k| k > 0.0).ok_or(Bad::Invalid)?;
            if !t.is_empty() {
                dynamic_tail(&mut t).ok_or(Bad::Invalid)?;
                return Err(refused(
                    "dynamic restarts take only a window and a margin (D,<n>,<K>)",
                ));
            }
            Restarts::Dynamic(base, k)
        }
        _ => return Err(Bad::Invalid),
    };
    s.restarts = Some(sched);
    Ok(())
}

/// The optional arguments of `D,<n>,<K>`: `<L>[,<f>[,<k>]][,<s>[,<w>]]`, checked only.
fn dynamic_tail(t: &mut Tokens<'_>) -> Option<()> {
    const AVG: [&str; 5] = ["d", "e", "l", "es", "ls"];
    const KEEP: [&str; 5] = ["n", "r", "b", "br", "rb"];
    t.uint()?;
    if let Some(fast) = t.opt_word(&AVG)? {
        if fast != 0 && !t.is_empty() && t.clone().word(&KEEP).is_some() {
            t.word(&KEEP);
        }
        if let Some(slow) = t.opt_word(&AVG)?
            && slow != 0
        {
            t.opt_uint()?;
        }
    }
    t.done()
}

/// `--sign-def=<sign>`.
pub(crate) fn sign_def(_: &mut Search, v: &str) -> Result<(), Bad> {
    let mut t = Tokens::new(v);
    let i = t.word(&["asp", "pos", "neg", "rnd"]).ok_or(Bad::Invalid)?;
    t.done().ok_or(Bad::Invalid)?;
    if i == 0 {
        // aspire's default sign is clasp's `asp`: atoms false, bodies true.
        Ok(())
    } else {
        Err(refused(
            "the default sign is asp's (atoms false, bodies true)",
        ))
    }
}

/// `--[no-]sign-fix`.
pub(crate) fn sign_fix(s: &mut Search, v: &str) -> Result<(), Bad> {
    s.sign_fix = Some(flag(v)?);
    Ok(())
}

/// A flag's value: `1` when given, a boolean when set in a configuration.
pub(crate) fn flag(v: &str) -> Result<bool, Bad> {
    let mut t = Tokens::new(v);
    let b = t.boolean().ok_or(Bad::Invalid)?;
    t.done().ok_or(Bad::Invalid)?;
    Ok(b)
}

/// `--rand-freq=<p>|no`.
pub(crate) fn rand_freq(s: &mut Search, v: &str) -> Result<(), Bad> {
    let p = if is_off(v) {
        0.0
    } else {
        let mut t = Tokens::new(v);
        let p = t.float().ok_or(Bad::Invalid)?;
        t.done().ok_or(Bad::Invalid)?;
        p
    };
    if !(0.0..=1.0).contains(&p) {
        return Err(Bad::Invalid);
    }
    s.rand_freq = Some(p);
    Ok(())
}

/// `--save-progress[=<n>]`.
pub(crate) fn save_progress(s: &mut Search, v: &str) -> Result<(), Bad> {
    let mut t = Tokens::new(v);
    let n = t.uint().ok_or(Bad::Invalid)?;
    t.done().ok_or(Bad::Invalid)?;
    s.save_progress = Some(n.min(u64::from(u32::MAX)) as u32);
    Ok(())
}

/// `--deletion=<algo>[,<n>][,<score>]|no`.
pub(crate) fn deletion(s: &mut Search, v: &str) -> Result<(), Bad> {
    if is_off(v) {
        s.deletion = Some(Deletion::Off);
        return Ok(());
    }
    let mut t = Tokens::new(v);
    t.word(&["basic", "sort", "ipSort", "ipHeap"])
        .ok_or(Bad::Invalid)?;
    let n = t.opt_uint().ok_or(Bad::Invalid)?.unwrap_or(75);
    let score = t
        .opt_word(&["activity", "lbd", "mixed"])
        .ok_or(Bad::Invalid)?;
    t.done().ok_or(Bad::Invalid)?;
    if !(1..=100).contains(&n) {
        return Err(Bad::Invalid);
    }
    // Without a score, aspire's own (LBD) is used; clasp's activity scores are not.
    if score.is_some_and(|s| s != 1) {
        return Err(refused("lemmas are scored by LBD (glue, then length)"));
    }
    s.deletion = Some(Deletion::Fraction(n as f64 / 100.0));
    Ok(())
}

/// `--del-glue=<n>[,<m>]`.
pub(crate) fn del_glue(s: &mut Search, v: &str) -> Result<(), Bad> {
    let mut t = Tokens::new(v);
    let n = t.uint().ok_or(Bad::Invalid)?;
    let m = t.opt_uint().ok_or(Bad::Invalid)?;
    t.done().ok_or(Bad::Invalid)?;
    if n > 15 || m.is_some_and(|m| m > 1) {
        return Err(Bad::Invalid);
    }
    if m == Some(1) {
        return Err(refused(
            "aspire has no size limit for glue lemmas to be left out of",
        ));
    }
    s.del_glue = Some(n as u32);
    Ok(())
}

/// `--del-cfl=<sched>|no`.
pub(crate) fn del_cfl(s: &mut Search, v: &str) -> Result<(), Bad> {
    if is_off(v) {
        return Err(refused("reductions are always scheduled by conflicts"));
    }
    let (kind, rest) = v.split_once(',').ok_or(Bad::Invalid)?;
    let mut t = Tokens::new(rest);
    let base = t.uint().filter(|&b| b > 0).ok_or(Bad::Invalid)?;
    match kind.to_ascii_lowercase().as_str() {
        "+" | "add" => {
            let inc = t.uint().ok_or(Bad::Invalid)?;
            let lim = t.opt_uint().ok_or(Bad::Invalid)?;
            t.done().ok_or(Bad::Invalid)?;
            if lim.is_some_and(|l| l > 0) {
                return Err(refused("a repeat limit of the schedule is not implemented"));
            }
            s.del_cfl = Some((base, inc));
            Ok(())
        }
        "f" | "fixed" | "l" | "luby" | "x" | "*" => Err(refused(
            "reductions follow an arithmetic schedule (+,<n>,<m>)",
        )),
        _ => Err(Bad::Invalid),
    }
}

/// `--strengthen=<mode>[,<type>][,<bump>]|no`.
pub(crate) fn strengthen(s: &mut Search, v: &str) -> Result<(), Bad> {
    if is_off(v) {
        s.strengthen = Some(false);
        return Ok(());
    }
    let mut t = Tokens::new(v);
    let mode = t.word(&["local", "recursive"]).ok_or(Bad::Invalid)?;
    let antes = t
        .opt_word(&["all", "short", "binary"])
        .ok_or(Bad::Invalid)?;
    let bump = if t.is_empty() {
        None
    } else {
        Some(t.boolean().ok_or(Bad::Invalid)?)
    };
    t.done().ok_or(Bad::Invalid)?;
    if mode != 1 || antes.is_some_and(|a| a != 0) || bump == Some(false) {
        return Err(refused(
            "lemmas are minimised recursively over all antecedents (recursive,all)",
        ));
    }
    s.strengthen = Some(true);
    Ok(())
}

/// `--score-res=<score>`.
pub(crate) fn score_res(s: &mut Search, v: &str) -> Result<(), Bad> {
    let mut t = Tokens::new(v);
    let i = t
        .word(&["auto", "min", "set", "multiset"])
        .ok_or(Bad::Invalid)?;
    t.done().ok_or(Bad::Invalid)?;
    s.score_res = match i {
        0 => None,
        1 => Some(false),
        2 => Some(true),
        _ => return Err(refused("a variable is bumped at most once per conflict")),
    };
    Ok(())
}

/// `--seed=<n>`.
pub(crate) fn seed(s: &mut Search, v: &str) -> Result<(), Bad> {
    let mut t = Tokens::new(v);
    let n = t.uint().ok_or(Bad::Invalid)?;
    t.done().ok_or(Bad::Invalid)?;
    s.seed = Some(n);
    Ok(())
}

/// `--opt-strategy=<strategy>[,<tactics>]` (clasp's grammar, including the numeric forms
/// of clasp 3.0 and 3.2).
pub(crate) fn opt_strategy(s: &mut Search, v: &str) -> Result<(), Bad> {
    const BB: [&str; 4] = ["lin", "hier", "inc", "dec"];
    const USC: [&str; 4] = ["oll", "one", "k", "pmres"];
    const TACTICS: [&str; 3] = ["disjoint", "succinct", "stratify"];
    let mut t = Tokens::new(v);
    // (usc?, algorithm index, tactic mask)
    let (usc, algo, opts) = if let Some(n) = t.clone().uint().filter(|&n| n < 20) {
        t.uint();
        legacy(n)
    } else {
        let usc = t.word(&["bb", "usc"]).ok_or(Bad::Invalid)? == 1;
        let mut algo = 0;
        let mut opts = 0;
        if !t.is_empty() {
            if let Some(n) = t.clone().uint().filter(|&n| n + u64::from(usc) * 4 < 20) {
                t.uint();
                (_, algo, opts) = legacy(n + u64::from(usc) * 4);
            } else if !usc {
                algo = t.word(&BB).ok_or(Bad::Invalid)?;
            } else {
                if let Some(a) = t.clone().word(&USC) {
                    t.word(&USC);
                    algo = a;
                    if a == 2 && t.clone().uint().is_some() {
                        t.uint();
                    }
                }
                if !t.is_empty() {
                    if let Some(mask) = t.clone().uint().filter(|&m| m < 8) {
                        t.uint();
                        opts = mask as u32;
                    } else {
                        while !t.is_empty() {
                            let i = t.word(&TACTICS).ok_or(Bad::Invalid)?;
                            opts |= 1 << i;
                        }
                    }
                }
            }
        }
        (usc, algo, opts)
    };
    t.done().ok_or(Bad::Invalid)?;
    if !usc && algo != 0 {
        return Err(refused(
            "branch-and-bound descends lexicographically (bb,lin) only",
        ));
    }
    if usc && (algo != 0 || opts & 3 != 0) {
        return Err(refused(
            "core-guided optimisation is OLL with stratification (usc,oll,stratify)",
        ));
    }
    s.opt_strategy = Some(if usc {
        OptStrategy::Usc
    } else {
        OptStrategy::Bb
    });
    Ok(())
}

/// clasp's `setOptLegacy`: `0..3` are bb's algorithms, `4..19` usc with option bits.
fn legacy(n: u64) -> (bool, usize, u32) {
    if n < 4 {
        return (false, n as usize, 0);
    }
    let bits = n - 4;
    let mut opts = 0;
    let mut algo = 0;
    if bits & 1 != 0 {
        opts |= 1;
    }
    if bits & 2 != 0 {
        opts |= 2;
    }
    if bits & 4 != 0 {
        algo = 3;
    }
    if bits & 8 != 0 {
        opts |= 4;
    }
    (true, algo, opts)
}

/// `--opt-usc-shrink=<algo>[,<limit>]|no`.
pub(crate) fn opt_usc_shrink(_: &mut Search, v: &str) -> Result<(), Bad> {
    if !is_off(v) {
        let mut t = Tokens::new(v);
        t.word(&["lin", "inv", "bin", "rgs", "exp", "min"])
            .ok_or(Bad::Invalid)?;
        t.opt_uint().ok_or(Bad::Invalid)?;
        t.done().ok_or(Bad::Invalid)?;
    }
    Err(refused(
        "each core is shrunk by one solve call on the core alone; the method cannot be chosen",
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn apply(f: fn(&mut Search, &str) -> Result<(), Bad>, v: &str) -> Result<Search, Bad> {
        let mut s = Search::default();
        f(&mut s, v).map(|_| s)
    }

    #[test]
    fn values_clingo_rejects_are_invalid() {
        for (f, v) in [
            (heuristic as fn(&mut Search, &str) -> Result<(), Bad>, "Foo"),
            (heuristic, "Vsids,92,5"),
            (heuristic, "Unit,5"),
            (restarts, "nonsense"),
            (restarts, "L"),
            (restarts, "L,0"),
            (restarts, "L,100,x"),
            (deletion, "basic,0"),
            (rand_freq, "2"),
            (rand_freq, "0.5x"),
            (sign_def, "foo"),
            (sign_def, "asp,1"),
            (dom_mod, "foo"),
            (dom_mod, "level,foo"),
            (dom_mod, "8"),
            (dom_mod, "true,32"),
            (dom_mod, "true,"),
            (dom_mod, "no,show"),
            (dom_mod, "true,show,14"),
        ] {
            assert_eq!(apply(f, v), Err(Bad::Invalid), "{v}");
        }
    }

    #[test]
    fn values_map_onto_the_cdcl_config() {
        let s = apply(heuristic, "vsids,92").unwrap();
        assert!((s.cdcl().var_decay - 0.92).abs() < 1e-12);
        let s = apply(restarts, "L,60").unwrap();
        assert_eq!(s.cdcl().luby_unit, 60);
        let c = apply(restarts, "D,100,0.5").unwrap().cdcl();
        assert_eq!(c.restarts, aspire_solve::RestartPolicy::Glucose);
        assert_eq!(c.restart_margin, 2.0);
        assert_eq!(
            apply(restarts, "no").unwrap().cdcl().restarts,
            aspire_solve::RestartPolicy::Never
        );
        assert_eq!(
            apply(deletion, "basic,40,lbd")
                .unwrap()
                .cdcl()
                .reduce_fraction,
            0.4
        );
        assert!(!apply(sign_fix, "1").unwrap().cdcl().phase_saving);
        assert!(matches!(apply(heuristic, "Berkmin"), Err(Bad::Refused(_))));
        assert!(matches!(apply(restarts, "x,100,1.5"), Err(Bad::Refused(_))));
    }

    #[test]
    fn dom_mod_values() {
        use aspire_solve::{AtomPick, DefaultModifier as M};
        let dm = |v| apply(dom_mod, v).unwrap().dom_mod.unwrap();
        let show = AtomPick {
            show: true,
            ..AtomPick::default()
        };
        assert_eq!(dm("true,show"), Some((M::True, show)));
        assert_eq!(dm("3,show"), Some((M::True, show)));
        assert_eq!(dm("pos,all,show"), Some((M::Pos, show)));
        assert_eq!(dm("level"), Some((M::Level, AtomPick::default())));
        assert_eq!(dm("level,all"), Some((M::Level, AtomPick::default())));
        let p = dm("false,14").unwrap().1;
        assert!(p.hcc && p.disj && p.opt && !p.scc && !p.show);
        assert_eq!(dm("no"), None);
        assert_eq!(dm("0"), None);
    }

    #[test]
    fn explicit_options_override_the_preset() {
        let mut s = Search::default();
        restarts(&mut s, "L,7").unwrap();
        configuration(&mut s, "tweety").unwrap();
        let c = s.cdcl();
        assert_eq!(c.luby_unit, 7);
        assert!((c.var_decay - 0.92).abs() < 1e-12);
    }

    #[test]
    fn opt_strategies() {
        assert_eq!(
            apply(opt_strategy, "bb").unwrap().opt_strategy,
            Some(OptStrategy::Bb)
        );
        assert_eq!(
            apply(opt_strategy, "usc,oll,stratify")
                .unwrap()
                .opt_strategy,
            Some(OptStrategy::Usc)
        );
        assert_eq!(
            apply(opt_strategy, "usc,stratify").unwrap().opt_strategy,
            Some(OptStrategy::Usc)
        );
        assert_eq!(
            apply(opt_strategy, "0").unwrap().opt_strategy,
            Some(OptStrategy::Bb)
        );
        assert!(matches!(
            apply(opt_strategy, "bb,hier"),
            Err(Bad::Refused(_))
        ));
        assert!(matches!(
            apply(opt_strategy, "usc,k,3"),
            Err(Bad::Refused(_))
        ));
        assert_eq!(apply(opt_strategy, "foo"), Err(Bad::Invalid));
    }
}
