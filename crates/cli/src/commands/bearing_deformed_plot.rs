//! `bearing_deformed.svg`: the FE bearings' sections at the operating load, one panel per
//! bearing and roller phase — every body's boundary undeformed (grey) and displaced by an
//! exaggeration factor stated in the panel's title (rings blue, rollers red), the loaded
//! contacts as arrows along the force on the roller (length ∝ force, the largest 6 % of the
//! housing radius). Data: `gearfe_components::bearing::outline::Outline` of each FE phase.
//! Written next to `components.json` by `gearfe stiffness --components` and `gearfe run`
//! whenever FE bearings ran.

use gearfe_components::bearing::outline::Outline;
use gearfe_components::run::ComponentsRun;
use plotters::prelude::*;
use std::error::Error;
use std::path::Path;

type R = Result<(), Box<dyn Error>>;

const RING: RGBColor = RGBColor(31, 119, 180);
const ROLLER: RGBColor = RGBColor(214, 39, 40);
const UNDEFORMED: RGBColor = RGBColor(175, 175, 175);

/// The FE outlines of a components run, labelled by bearing name.
pub fn outlines(run: &ComponentsRun) -> Vec<(String, &Outline)> {
    run.bearings
        .iter()
        .filter_map(|b| Some((b.spec.name.clone(), b.fe.as_ref()?)))
        .flat_map(|(n, fe)| fe.outlines.iter().map(move |o| (n.clone(), o)))
        .collect()
}

/// A 1-2-5 × 10^k factor not above `x`.
fn round_down(x: f64) -> f64 {
    let p = 10f64.powf(x.log10().floor());
    [5.0, 2.0, 1.0]
        .into_iter()
        .map(|m| m * p)
        .find(|v| *v <= x)
        .unwrap_or(p)
}

/// Draws the outlines into `path` (two panels per row); an error if there are none.
pub fn bearing_deformed(outlines: &[(String, &Outline)], path: &Path) -> R {
    if outlines.is_empty() {
        return Err("no FE bearing outlines to draw".into());
    }
    let cols = 2;
    let rows = outlines.len().div_ceil(cols);
    gearfe_lpm::plot::write_svg(path, |out| {
        let root = SVGBackend::with_string(out, (1100, 570 * rows as u32)).into_drawing_area();
        root.fill(&WHITE)?;
        for (area, (name, o)) in root.split_evenly((rows, cols)).iter().zip(outlines) {
            let pts = || o.bodies.iter().flat_map(|b| b.loops.iter().flatten());
            let r = pts().map(|p| p[0].hypot(p[1])).fold(0.0f64, f64::max);
            let umax = pts().map(|p| p[2].hypot(p[3])).fold(0.0f64, f64::max);
            if r <= 0.0 {
                continue;
            }
            let scale = if umax > 0.0 {
                round_down(0.04 * r / umax)
            } else {
                1.0
            };
            let area = area.titled(
                &format!(
                    "{name} {}: displacements × {scale:.0e} (grey: undeformed)",
                    o.phase
                ),
                ("sans-serif", 15),
            )?;
            // Equal scales in x and y: the range of the longer side widened.
            let (w, h) = area.dim_in_pixel();
            let (ax, ay) = (
                (w as f64 / h as f64).max(1.0),
                (h as f64 / w as f64).max(1.0),
            );
            let e = 1.08 * r * 1e3;
            let mut chart = ChartBuilder::on(&area)
                .margin(6)
                .build_cartesian_2d(-e * ax..e * ax, -e * ay..e * ay)?;
            for b in &o.bodies {
                let color = if b.name.starts_with("roller") {
                    ROLLER
                } else {
                    RING
                };
                for lp in &b.loops {
                    chart.draw_series(LineSeries::new(
                        lp.iter().map(|p| (p[0] * 1e3, p[1] * 1e3)),
                        UNDEFORMED.stroke_width(1),
                    ))?;
                    chart.draw_series(LineSeries::new(
                        lp.iter()
                            .map(|p| ((p[0] + scale * p[2]) * 1e3, (p[1] + scale * p[3]) * 1e3)),
                        color.stroke_width(1),
                    ))?;
                }
            }
            let fmax = o.contacts.iter().map(|c| c[6]).fold(0.0f64, f64::max);
            for c in o.contacts.iter().filter(|_| fmax > 0.0) {
                let l = 0.06 * r * c[6] / fmax * 1e3;
                let p0 = ((c[0] + scale * c[2]) * 1e3, (c[1] + scale * c[3]) * 1e3);
                let (nx, ny) = (c[4], c[5]);
                let p1 = (p0.0 + l * nx, p0.1 + l * ny);
                let hl = 0.3 * l;
                let head = |s: f64| {
                    (
                        p1.0 - hl * (nx * 0.87 - s * ny * 0.5),
                        p1.1 - hl * (ny * 0.87 + s * nx * 0.5),
                    )
                };
                chart.draw_series(LineSeries::new([p0, p1], BLACK.stroke_width(1)))?;
                chart.draw_series(LineSeries::new(
                    [head(1.0), p1, head(-1.0)],
                    BLACK.stroke_width(1),
                ))?;
            }
        }
        root.present()?;
        Ok(())
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use gearfe_components::bearing::outline::OutlineBody;

    fn circle(c: [f64; 2], r: f64, u: [f64; 2]) -> Vec<[f64; 4]> {
        (0..=24)
            .map(|k| {
                let a = std::f64::consts::TAU * k as f64 / 24.0;
                [c[0] + r * a.cos(), c[1] + r * a.sin(), u[0], u[1]]
            })
            .collect()
    }

    fn count(svg: &str, color: RGBColor) -> usize {
        let hex = format!("#{:02X}{:02X}{:02X}", color.0, color.1, color.2);
        svg.split("<polyline")
            .skip(1)
            .filter(|el| {
                el.split("/>")
                    .next()
                    .is_some_and(|a| a.to_uppercase().contains(&hex))
            })
            .count()
    }

    #[test]
    fn every_body_is_drawn_undeformed_and_deformed() {
        // Two rings (two loops each) and three rollers, the inner ring and one roller moved.
        let mut bodies = vec![
            OutlineBody {
                name: "inner".into(),
                loops: vec![
                    circle([0.0, 0.0], 0.02, [0.0, -1e-6]),
                    circle([0.0, 0.0], 0.025, [0.0, -1e-6]),
                ],
            },
            OutlineBody {
                name: "outer".into(),
                loops: vec![
                    circle([0.0, 0.0], 0.035, [0.0; 2]),
                    circle([0.0, 0.0], 0.04, [0.0; 2]),
                ],
            },
        ];
        for j in 0..3 {
            let a = -1.5 + 0.8 * j as f64;
            bodies.push(OutlineBody {
                name: format!("roller_{j}"),
                loops: vec![circle(
                    [0.03 * a.cos(), 0.03 * a.sin()],
                    0.005,
                    [0.0, if j == 0 { -5e-7 } else { 0.0 }],
                )],
            });
        }
        let o = Outline {
            phase: "on_roller".into(),
            bodies,
            contacts: vec![[0.0, -0.025, 0.0, -1e-6, 0.0, 1.0, 10.0]],
        };
        let dir = std::env::temp_dir().join(format!("gearfe-deformed-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let f = dir.join("bearing_deformed.svg");
        bearing_deformed(&[("B1".to_string(), &o), ("B1".to_string(), &o)], &f).unwrap();
        let svg = std::fs::read_to_string(&f).unwrap();
        assert!(svg.trim_start().starts_with("<svg") && svg.trim_end().ends_with("</svg>"));
        // Per panel: 4 ring loops, 3 roller loops deformed; 7 loops undeformed.
        assert_eq!(count(&svg, RING), 2 * 4);
        assert_eq!(count(&svg, ROLLER), 2 * 3);
        assert_eq!(count(&svg, UNDEFORMED), 2 * 7);
        // The factor maps the largest displacement (1 µm) to ≤ 4 % of the 40 mm radius.
        assert!(svg.contains("× 1e3"), "title states the factor");
        std::fs::remove_dir_all(&dir).ok();
        assert!(bearing_deformed(&[], &f).is_err());
    }
}
