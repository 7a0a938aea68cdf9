//! The files `landing reproduce` writes, built in memory: the window and
//! boundary CSVs and `REPORT.md`, every claim beside the number computed
//! (docs/model.md §8).

use std::fmt::Write as _;

use crate::output;
use crate::plot::{self, PlotError};

use super::claims::{ABOUT_JX, ABOUT_JY, ABOUT_OMEGA, ABOUT_THETA, ABOUT_TIME, ABOUT_WIDTH};
use super::{figures, flight, Claim, Fig3, Reproduction, OMEGA_STEPS};

/// The names of the files `landing reproduce` writes ([`files`], in its
/// order), known before anything is computed so that the output folder can
/// be checked first.
pub const FILES: [&str; 11] = [
    "windows-single.csv",
    "windows-double.csv",
    "boundaries.csv",
    "fig3.svg",
    "fig4.svg",
    "fig5.svg",
    "fig6.svg",
    "fig7.svg",
    "fig8.svg",
    "fig9.svg",
    "REPORT.md",
];

/// Everything `landing reproduce` writes: `(file name, contents)`, named as
/// [`FILES`], built in memory first so that a failure leaves no partial
/// output.
pub fn files(
    main: &Reproduction,
    other: &Reproduction,
) -> Result<Vec<(String, String)>, PlotError> {
    let mut out = Vec::new();
    for d in main.dismounts() {
        out.push((
            format!("windows-{}.csv", d.label),
            output::windows_csv(&d.windows),
        ));
    }
    out.push(("boundaries.csv".to_string(), boundaries_csv(main)));
    let fig3 = Fig3::compute();
    out.push((
        "fig3.svg".to_string(),
        plot::svg(&[fig3.chart()], (900, 620))?,
    ));
    for (name, chart) in figures(main) {
        out.push((name, chart?));
    }
    let flown = flight::fly_paper_dismounts();
    out.push(("REPORT.md".to_string(), report(main, other, &fig3, &flown)));
    Ok(out)
}

/// Figs. 5–7 data: the model's state on both boundaries of every window.
pub fn boundaries_csv(r: &Reproduction) -> String {
    let header = [
        "dismount",
        "boundary",
        "omega0_rad_s",
        "icm_kg_m2",
        "r_m",
        "theta0_rad",
        "theta_i_rad",
        "omega_i_rad_s",
        "impulse_x_n_s",
        "impulse_y_n_s",
        "theta_f_rad",
    ];
    let mut rows: Vec<Vec<String>> = Vec::new();
    for d in r.dismounts() {
        for (name, evals) in [("theta0_min", &d.forward), ("theta0_max", &d.backward)] {
            for e in evals {
                rows.push(vec![
                    d.label.to_string(),
                    name.to_string(),
                    crate::fmt::num(e.omega0_rad_s),
                    crate::fmt::num(e.icm_kg_m2),
                    crate::fmt::num(e.r_m),
                    crate::fmt::num(e.theta0_rad),
                    crate::fmt::num(e.theta_i_rad),
                    crate::fmt::num(e.omega_i_rad_s),
                    crate::fmt::num(e.impulse_x_n_s),
                    crate::fmt::num(e.impulse_y_n_s),
                    e.theta_f_rad.map(crate::fmt::num).unwrap_or_default(),
                ]);
            }
        }
    }
    output::csv_text(&header, rows)
}

/// `REPORT.md`: every claim beside the number computed, for the main rule,
/// then the same checks under the other rule for comparison.
/// `flown` is the flight section's data ([`flight::fly_paper_dismounts`]);
/// an error there is written into the section, not raised.
pub fn report(
    main: &Reproduction,
    other: &Reproduction,
    fig3: &Fig3,
    flown: &Result<[flight::FlownDismount; 2], flight::FlightReproductionError>,
) -> String {
    let mut s = String::new();
    let claims = main.claims();
    let held = claims.iter().filter(|c| c.holds).count();
    let _ = writeln!(s, "# Reproduction of Sheets & Hubbard (2007), Figs. 4–9\n");
    let _ = writeln!(
        s,
        "Written by `landing reproduce` from the built-in problems `paper-single` and `paper-double` \
         (Tables 1–2, Fig. 3 curve of docs/model.md), {} values of ω0 per dismount over [H/Imax, H/Imin]. \
         The claims are docs/model.md \"What reproduced means\"; \"about\" in an envelope is taken as half a \
         minor grid division of the figure's axis (θi ±{ABOUT_THETA} rad, ωi ±{ABOUT_OMEGA} rad/s, \
         Jx ±{ABOUT_JX} N s, Jy ±{ABOUT_JY} N s, width ±{ABOUT_WIDTH} rad, time ±{ABOUT_TIME} s).\n",
        OMEGA_STEPS
    );
    let _ = writeln!(
        s,
        "## Balance rule `{}` (the default): {held} of {} claims hold\n",
        main.rule.as_str(),
        claims.len()
    );
    claims_table(&mut s, &claims);
    let oc = other.claims();
    let _ = writeln!(
        s,
        "\n## For comparison, balance rule `{}`: {} of {} claims hold\n",
        other.rule.as_str(),
        oc.iter().filter(|c| c.holds).count(),
        oc.len()
    );
    let _ = writeln!(
        s,
        "docs/model.md expects this rule to give visibly narrower double-somersault windows than the paper plots.\n"
    );
    claims_table(&mut s, &oc);
    let _ = writeln!(
        s,
        "\n## Figures and data (balance rule `{}`)\n",
        main.rule.as_str()
    );
    for (f, what) in [
        (
            "fig3.svg",
            "Fig. 3, the paper's r(Icm) beside the paper-gymnast body's (section below)",
        ),
        (
            "fig4.svg",
            "Fig. 4, bands of landing windows with the static windows",
        ),
        ("fig5.svg", "Fig. 5, post-impact θi on both boundaries"),
        ("fig6.svg", "Fig. 6, post-impact ωi on both boundaries"),
        ("fig7.svg", "Fig. 7, impulses Jx and Jy on both boundaries"),
        ("fig8.svg", "Fig. 8, window width against ω0"),
        ("fig9.svg", "Fig. 9, time in window against ω0"),
        (
            "windows-single.csv",
            "the single's windows (the `landing window` CSV)",
        ),
        ("windows-double.csv", "the double's windows"),
        (
            "boundaries.csv",
            "the model's state on both boundaries (Figs. 5–7 data)",
        ),
    ] {
        let _ = writeln!(s, "- [`{f}`]({f}): {what}");
    }
    let _ = writeln!(s, "\n![Fig. 4](fig4.svg)");
    fig3.report_section(&mut s);
    match flown {
        Ok(f) => flight::report_section(f, &mut s),
        Err(e) => {
            let _ = writeln!(s, "\n## Flight\n\nNot computed: {e}.");
        }
    }
    s
}

fn claims_table(s: &mut String, claims: &[Claim]) {
    let _ = writeln!(s, "| # | the paper (docs/model.md) | this run | holds |");
    let _ = writeln!(s, "|---|---|---|---|");
    for c in claims {
        let _ = writeln!(
            s,
            "| {} | {} | {} | {} |",
            c.id,
            c.claim,
            c.computed,
            if c.holds { "yes" } else { "**no**" }
        );
    }
}
