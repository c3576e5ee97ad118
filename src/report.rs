//! The handout page of `fuzzyarm report`: the metrics table, the L2 bounds, the paper's claims
//! with their verdicts and the figures inline as SVG, in one self-contained HTML file.

use crate::figures::{Figure, figure_svg};
use anyhow::Result;
use fuzzyarm::claims::{self, ClaimResult, Verdict};
use fuzzyarm::config::Config;
use fuzzyarm::metrics::METRICS;
use fuzzyarm::sim::RunOutput;

/// What a report shows.
pub struct Report<'a> {
    pub config: &'a Config,
    pub runs: &'a [RunOutput],
    pub claims: &'a [ClaimResult],
    /// Whether the configuration is the shipped preset the paper's figures refer to.
    pub unchanged_preset: bool,
    pub figures: &'a [Figure],
}

/// `text` safe inside HTML.
fn html(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// The whole page.
pub fn page(report: &Report<'_>) -> Result<String> {
    let config = report.config;
    let name = config.shown_name();
    let mut page = format!(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>fuzzyarm report: {}</title>\n<style>\n{STYLE}\n</style>\n</head>\n<body>\n",
        html(name),
    );
    page.push_str(&format!(
        "<h1>fuzzyarm: {}</h1>\n<p>{}</p>\n<p>dt = {} s, {:?} control, period {} s, horizon {} s. Per-joint values as joint 1 / joint 2 / ... The model is the consistent one of docs/model.md, not the printed equations where they differ.</p>\n",
        html(name),
        html(&config.description),
        config.simulation.dt,
        config.simulation.evaluation,
        config.simulation.control_period(),
        config.simulation.horizon
    ));
    metrics_section(&mut page, report.runs);
    claims_section(&mut page, report);
    page.push_str("<h2>Figures</h2>\n");
    for figure in report.figures {
        page.push_str(&format!(
            "<figure>\n{}\n<figcaption>{}</figcaption>\n</figure>\n",
            figure_svg(figure)?,
            html(&figure.title)
        ));
    }
    page.push_str(
        "<p class=\"foot\">Written by <code>fuzzyarm report</code>.</p>\n</body>\n</html>\n",
    );
    Ok(page)
}

/// The metrics table (one row per metric of the table), the divergences and the L2 bounds.
fn metrics_section(page: &mut String, runs: &[RunOutput]) {
    page.push_str("<h2>Metrics</h2>\n<table>\n<tr><th></th>");
    for run in runs {
        page.push_str(&format!("<th>{}</th>", html(run.kind.label())));
    }
    page.push_str("</tr>\n");
    for metric in METRICS {
        page.push_str(&format!("<tr><td>{}</td>", html(&metric.row_label())));
        for run in runs {
            page.push_str(&format!("<td>{}</td>", html(&metric.text(&run.metrics))));
        }
        page.push_str("</tr>\n");
    }
    page.push_str("</table>\n");
    for run in runs {
        if let Some(divergence) = &run.divergence {
            page.push_str(&format!(
                "<p class=\"warn\">{} diverged at t = {:.4} s: {}; its figures stop there.</p>\n",
                html(run.kind.label()),
                divergence.time,
                html(&divergence.reason)
            ));
        }
    }
    let bounds: Vec<String> = runs
        .iter()
        .filter_map(|run| {
            let bound = run.metrics.l2_bound?;
            Some(format!(
                "<li>{}: {}</li>",
                html(run.kind.label()),
                html(&bound.describe())
            ))
        })
        .collect();
    if !bounds.is_empty() {
        page.push_str(&format!(
            "<p>The L2 bound of Eq. 12, J_s = int |s|^2 dt &lt;= B:</p>\n<ul>\n{}\n</ul>\n",
            bounds.join("\n")
        ));
    }
}

fn claims_section(page: &mut String, report: &Report<'_>) {
    page.push_str("<h2>The paper's claims</h2>\n");
    if report.claims.is_empty() {
        page.push_str("<p>The paper reports no figures for this scenario.</p>\n");
        return;
    }
    if !report.unchanged_preset {
        page.push_str("<p class=\"warn\">This configuration differs from the shipped preset; the paper's figures refer to the preset.</p>\n");
    }
    page.push_str(&format!(
        "<p>Held: a figure or ratio read off the paper's plots (~x) within a factor {} of it either way; a bound of the paper's (&lt;= x) as stated.</p>\n<table>\n<tr><th>section</th><th>claim</th><th>expected</th><th>measured</th><th>verdict</th></tr>\n",
        claims::SLACK
    ));
    for r in report.claims {
        let measured = r.measured.map_or("-".to_string(), |m| format!("{m:.3e}"));
        let class = match r.verdict {
            Verdict::Held => "held",
            Verdict::Reference => "reference",
            _ => "not-held",
        };
        page.push_str(&format!(
            "<tr class=\"{class}\"><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
            html(r.section),
            html(r.claim),
            html(&r.expected),
            html(&measured),
            html(&r.verdict.to_string())
        ));
    }
    page.push_str("</table>\n");
    for baselines in claims::assumed_baselines(report.claims) {
        page.push_str(&format!(
            "<p>Comparisons with a baseline assume {}.</p>\n",
            html(&claims::baselines_text(baselines))
        ));
    }
}

/// The page's look: plain, printable.
const STYLE: &str =
    "body { font-family: system-ui, sans-serif; max-width: 1140px; margin: 2em auto; color: #222; }
table { border-collapse: collapse; margin: 1em 0; font-size: 14px; }
td, th { border: 1px solid #ccc; padding: 3px 8px; text-align: left; }
td { font-family: ui-monospace, monospace; }
tr.held td:last-child { color: #17803d; } tr.not-held td:last-child { color: #c0392b; }
.warn { color: #b35900; } figure { margin: 1.5em 0; } figure svg { max-width: 100%; height: auto; }
figcaption { font-size: 14px; color: #555; } .foot { color: #777; font-size: 13px; }";
