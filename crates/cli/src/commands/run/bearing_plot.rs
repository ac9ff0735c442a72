//! `bearing_curves.svg` of `gearfe run`: for each bearing, the tangent (solid) and secant
//! (dashed) radial stiffness along the operating load against the load, for every model of
//! `stiffness/components/components.json` (FE where it ran, Palmgren / Harris, ISO/TS 16281) and
//! both roller phases (the phase with a roller on the load line drawn darker), with the
//! operating load marked. Log–log: roller contact stiffens with load, and a clearance makes the
//! secant far softer than the tangent.

use plotters::prelude::*;
use std::error::Error;
use std::path::Path;

type R = Result<(), Box<dyn Error>>;

const COLORS: [RGBColor; 4] = [
    RGBColor(214, 39, 40),
    RGBColor(31, 119, 180),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
];

/// (force, tangent, secant) of one phase's curve, positive values only.
fn points(phase: &serde_json::Value) -> Vec<(f64, f64, f64)> {
    phase["curve"]
        .as_array()
        .map(|c| {
            c.iter()
                .filter_map(|p| {
                    let f = p["force_n"].as_f64()?;
                    let t = p["tangent_n_per_m"].as_f64()?;
                    let s = p["secant_n_per_m"].as_f64()?;
                    (f > 0.0 && t > 0.0 && s > 0.0).then_some((f, t, s))
                })
                .collect()
        })
        .unwrap_or_default()
}

/// Draws every bearing of the components report into `path`; an error if there is none.
pub fn bearing_curves(components: &serde_json::Value, path: &Path) -> R {
    gearfe_lpm::plot::write_svg(path, |out| draw(components, out))
}

/// [`bearing_curves`] drawn into `out`.
fn draw(components: &serde_json::Value, out: &mut String) -> R {
    let bearings = components["bearings"]
        .as_array()
        .filter(|b| !b.is_empty())
        .ok_or("no bearings in the components report")?;
    let cols = 2;
    let rows = bearings.len().div_ceil(cols);
    let root = SVGBackend::with_string(out, (1100, 360 * rows as u32)).into_drawing_area();
    root.fill(&WHITE)?;
    for (area, b) in root.split_evenly((rows, cols)).iter().zip(bearings) {
        let models = b["models"].as_array().cloned().unwrap_or_default();
        let all: Vec<(f64, f64, f64)> = models
            .iter()
            .flat_map(|m| m["phases"].as_array().cloned().unwrap_or_default())
            .flat_map(|p| points(&p))
            .collect();
        if all.is_empty() {
            continue;
        }
        let fold = |f: fn(f64, f64) -> f64, init: f64, g: fn(&(f64, f64, f64)) -> f64| {
            all.iter().map(g).fold(init, f)
        };
        let (f0, f1) = (
            fold(f64::min, f64::MAX, |p| p.0),
            fold(f64::max, 0.0, |p| p.0),
        );
        let k0 = fold(f64::min, f64::MAX, |p| p.1.min(p.2));
        let k1 = fold(f64::max, 0.0, |p| p.1.max(p.2));
        let name = b["name"].as_str().unwrap_or("?");
        let mut chart = ChartBuilder::on(area)
            .caption(
                format!("{name}: tangent (solid) and secant (dashed) stiffness"),
                ("sans-serif", 14),
            )
            .margin(8)
            .x_label_area_size(34)
            .y_label_area_size(64)
            .build_cartesian_2d(
                (f0 * 0.8..f1 * 1.25).log_scale(),
                (k0 * 0.5..k1 * 2.0).log_scale(),
            )?;
        chart
            .configure_mesh()
            .x_desc("radial load along the operating reaction (N)")
            .y_desc("stiffness (N/m)")
            .y_label_formatter(&|y| format!("{y:.0e}"))
            .draw()?;
        for (i, m) in models.iter().enumerate() {
            let color = COLORS[i % COLORS.len()];
            let label = m["model"].as_str().unwrap_or("?").to_string();
            let phases = m["phases"].as_array().cloned().unwrap_or_default();
            for (j, ph) in phases.iter().enumerate() {
                let pts = points(ph);
                let c: RGBAColor = if j == 0 {
                    color.to_rgba()
                } else {
                    color.mix(0.45)
                };
                let line = chart.draw_series(LineSeries::new(
                    pts.iter().map(|p| (p.0, p.1)),
                    c.stroke_width(2),
                ))?;
                if j == 0 {
                    line.label(label.clone()).legend(move |(x, y)| {
                        PathElement::new(vec![(x, y), (x + 14, y)], color.stroke_width(2))
                    });
                }
                chart.draw_series(DashedLineSeries::new(
                    pts.iter().map(|p| (p.0, p.2)),
                    5,
                    4,
                    c.stroke_width(1),
                ))?;
            }
        }
        if let Some(f) = b["operating_force_n"]
            .as_array()
            .and_then(|v| Some(v.first()?.as_f64()?.hypot(v.get(1)?.as_f64()?)))
        {
            if f > f0 * 0.8 && f < f1 * 1.25 {
                chart.draw_series(LineSeries::new(
                    [(f, k0 * 0.5), (f, k1 * 2.0)],
                    BLACK.stroke_width(1),
                ))?;
            }
        }
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .position(SeriesLabelPosition::LowerRight)
            .draw()?;
    }
    root.present()?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_bearing_and_model_is_drawn() {
        let curve = |k: f64| {
            serde_json::json!([
                {"force_n": 10.0, "tangent_n_per_m": k, "secant_n_per_m": k / 10.0},
                {"force_n": 1000.0, "tangent_n_per_m": 5.0 * k, "secant_n_per_m": k}
            ])
        };
        let comp = serde_json::json!({"bearings": [
            {"name": "A1", "operating_force_n": [0.0, 20.0], "models": [
                {"model": "palmgren", "phases": [{"curve": curve(1e8)}, {"curve": curve(2e8)}]},
                {"model": "fe", "phases": [{"curve": curve(3e8)}]}]},
            {"name": "B2", "operating_force_n": [3.0, 4.0], "models": [
                {"model": "iso16281_straight", "phases": [{"curve": curve(1e9)}]}]}
        ]});
        let dir = std::env::temp_dir().join(format!("gearfe_bplot_{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let f = dir.join("b.svg");
        bearing_curves(&comp, &f).unwrap();
        let svg = std::fs::read_to_string(&f).unwrap();
        for needle in [
            "A1:",
            "B2:",
            "\npalmgren\n",
            "\nfe\n",
            "\niso16281_straight\n",
        ] {
            assert!(svg.contains(needle), "{needle} in the plot");
        }
        assert!(bearing_curves(&serde_json::json!({"bearings": []}), &f).is_err());
    }
}
