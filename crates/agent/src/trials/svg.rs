//! The trials' chart: a plain SVG written by hand (no plotting library).
//!
//! Two panels share the scenarios on the horizontal axis. The upper one has a bar per
//! scenario for the execution-unit ratio of the two controllers (first / second), with
//! the line 1 where they are equal; the lower one has a bar per controller for the
//! accuracy, 0 to 100%. Every number is also written on its bar, so the chart reads
//! without a legend for the scale. Text is escaped; the layout depends only on the
//! number of scenarios.

use super::Results;
use super::report::{Row, rows};
use std::fmt::Write as _;

const COLOURS: [&str; 2] = ["#d95f02", "#1b9e77"];
const RATIO_COLOUR: &str = "#7570b3";

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// The chart of the results.
pub fn svg(results: &Results) -> String {
    let rows: Vec<Row> = rows(results);
    let names: Vec<&str> = results.controllers.iter().map(|c| c.name()).collect();
    let group = 110.0;
    let left = 70.0;
    let width = left + group * rows.len() as f64 + 20.0;
    let panel = 170.0;
    let top1 = 60.0;
    let top2 = top1 + panel + 70.0;
    let height = top2 + panel + 60.0;
    let mut o = String::new();
    let _ = writeln!(
        o,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{width:.0}" height="{height:.0}" viewBox="0 0 {width:.0} {height:.0}" font-family="sans-serif" font-size="12">"#
    );
    let _ = writeln!(o, r#"<rect width="100%" height="100%" fill="white"/>"#);
    let _ = writeln!(
        o,
        r#"<text x="{left}" y="24" font-size="15" font-weight="bold">{}</text>"#,
        escape(&results.name)
    );
    // Upper panel: the execution-unit ratio.
    let ratio = |r: &Row| r.ratios.map(|x| x[4].mean).filter(|m| m.is_finite());
    let max = rows
        .iter()
        .filter_map(ratio)
        .fold(1.0_f64, f64::max)
        .max(1.0)
        * 1.15;
    let y1 = |v: f64| top1 + panel - panel * v / max;
    let title1 = if names.len() == 2 {
        format!(
            "execution units, {} / {} (mean of the pairs' ratios)",
            names[0], names[1]
        )
    } else {
        "execution units: needs two controllers".to_string()
    };
    axis(&mut o, left, top1, panel, &title1, width);
    let _ = writeln!(
        o,
        r##"<line x1="{left}" x2="{:.1}" y1="{:.1}" y2="{:.1}" stroke="#444" stroke-dasharray="4 3"/><text x="{:.1}" y="{:.1}" text-anchor="end">1</text>"##,
        width - 20.0,
        y1(1.0),
        y1(1.0),
        left - 6.0,
        y1(1.0) + 4.0
    );
    for (i, r) in rows.iter().enumerate() {
        let x = left + group * i as f64 + 25.0;
        if let Some(v) = ratio(r) {
            let _ = writeln!(
                o,
                r#"<rect x="{x:.1}" y="{:.1}" width="60" height="{:.1}" fill="{RATIO_COLOUR}"/><text x="{:.1}" y="{:.1}" text-anchor="middle">{v:.2}</text>"#,
                y1(v),
                top1 + panel - y1(v),
                x + 30.0,
                y1(v) - 4.0
            );
        }
        label(&mut o, x + 30.0, top1 + panel + 16.0, &r.name);
    }
    // Lower panel: the accuracies.
    let y2 = |v: f64| top2 + panel - panel * v / 100.0;
    axis(
        &mut o,
        left,
        top2,
        panel,
        "accuracy: runs that reached the goal",
        width,
    );
    for (v, t) in [(0.0, "0%"), (50.0, "50%"), (100.0, "100%")] {
        let _ = writeln!(
            o,
            r##"<text x="{:.1}" y="{:.1}" text-anchor="end">{t}</text><line x1="{left}" x2="{:.1}" y1="{:.1}" y2="{:.1}" stroke="#ddd"/>"##,
            left - 6.0,
            y2(v) + 4.0,
            width - 20.0,
            y2(v),
            y2(v)
        );
    }
    let bar = 60.0 / names.len().max(1) as f64;
    for (i, r) in rows.iter().enumerate() {
        let x0 = left + group * i as f64 + 25.0;
        for (c, a) in r.accuracy.iter().enumerate() {
            let x = x0 + bar * c as f64;
            let a = if a.is_finite() { *a } else { 0.0 };
            let _ = writeln!(
                o,
                r#"<rect x="{x:.1}" y="{:.1}" width="{:.1}" height="{:.1}" fill="{}"/><text x="{:.1}" y="{:.1}" text-anchor="middle" font-size="10">{a:.0}</text>"#,
                y2(a),
                bar - 2.0,
                top2 + panel - y2(a),
                COLOURS[c % 2],
                x + bar / 2.0 - 1.0,
                y2(a) - 3.0
            );
        }
        label(&mut o, x0 + 30.0, top2 + panel + 16.0, &r.name);
    }
    for (c, n) in names.iter().enumerate() {
        let x = left + 110.0 * c as f64;
        let y = height - 18.0;
        let _ = writeln!(
            o,
            r#"<rect x="{x:.1}" y="{:.1}" width="12" height="12" fill="{}"/><text x="{:.1}" y="{y:.1}">{}</text>"#,
            y - 10.0,
            COLOURS[c % 2],
            x + 16.0,
            escape(n)
        );
    }
    o.push_str("</svg>\n");
    o
}

/// A panel's frame and title.
fn axis(o: &mut String, left: f64, top: f64, panel: f64, title: &str, width: f64) {
    let _ = writeln!(
        o,
        r##"<text x="{left}" y="{:.1}" font-weight="bold">{}</text><line x1="{left}" x2="{left}" y1="{top:.1}" y2="{:.1}" stroke="#444"/><line x1="{left}" x2="{:.1}" y1="{:.1}" y2="{:.1}" stroke="#444"/>"##,
        top - 12.0,
        escape(title),
        top + panel,
        width - 20.0,
        top + panel,
        top + panel
    );
}

fn label(o: &mut String, x: f64, y: f64, text: &str) {
    let _ = writeln!(
        o,
        r#"<text x="{x:.1}" y="{y:.1}" text-anchor="middle">{}</text>"#,
        escape(text)
    );
}
