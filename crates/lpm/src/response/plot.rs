//! SVG plots of a response sweep: healthy against cracked spectra and one revolution of the time
//! signal (per monitor signal), the mesh-stiffness curves that drove them, and the indicators
//! against crack depth. Every line is named in a legend (the case, or the mesh whose harmonics
//! it marks).

use super::report::{mesh_model_order, ResponseReport};
use crate::error::LpmError;
use crate::plot::write_svg;
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;
use std::error::Error;
use std::path::Path;

type R = Result<(), Box<dyn Error>>;

fn color(i: usize, n: usize) -> RGBColor {
    if i == 0 {
        return BLACK;
    }
    if n <= 2 {
        return RED;
    }
    // Blue → red over the crack depths.
    let t = (i - 1) as f64 / (n - 2).max(1) as f64;
    RGBColor((40.0 + 215.0 * t) as u8, 60, (220.0 - 200.0 * t) as u8)
}

/// The y range of `values` with a 5 % margin; when they are all equal (or absent), first
/// widened by `flat(lo)` on each side.
fn padded_range<'a>(
    values: impl Iterator<Item = &'a f64>,
    flat: impl Fn(f64) -> f64,
) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for &v in values {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    if hi.partial_cmp(&lo) != Some(std::cmp::Ordering::Greater) {
        let w = flat(lo);
        lo -= w;
        hi += w;
    }
    let pad = 0.05 * (hi - lo);
    (lo - pad, hi + pad)
}

type Chart<'a, 'b> = ChartContext<'a, SVGBackend<'b>, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

/// One line per case of `curve(case)` over one revolution (0…360°), named in the legend.
fn revolution_lines<'c>(
    chart: &mut Chart,
    r: &'c ResponseReport,
    curve: impl Fn(usize) -> &'c [f64],
) -> R {
    for c in 0..r.data.len() {
        let col = color(c, r.data.len());
        let x = curve(c);
        let n = x.len().max(1);
        chart
            .draw_series(LineSeries::new(
                x.iter()
                    .enumerate()
                    .map(|(i, &v)| (360.0 * i as f64 / n as f64, v)),
                col,
            ))?
            .label(r.cases[c].name.clone())
            .legend(move |(x, y)| PathElement::new([(x, y), (x + 16, y)], col));
    }
    Ok(())
}

/// The legend box of these plots.
fn legend<'a, 'b: 'a, CT: CoordTranslate>(chart: &mut ChartContext<'a, SVGBackend<'b>, CT>) -> R {
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .draw()?;
    Ok(())
}

fn spectrum(r: &ResponseReport, k: usize, out: &mut String) -> R {
    let (name, unit) = &r.signals[k];
    let last = r.data.len() - 1;
    let sel: Vec<usize> = if last == 0 { vec![0] } else { vec![last, 0] };
    let band = r.spectrum.band_hz[1];
    let amax = sel
        .iter()
        .flat_map(|&c| r.data[c].spectra[k].iter().skip(1))
        .fold(0.0_f64, |a, &b| a.max(b));
    let amax = if amax > 0.0 { amax } else { 1.0 };
    let lo = amax * 1e-6;
    let root = SVGBackend::with_string(out, (1200, 600)).into_drawing_area();
    root.fill(&WHITE)?;
    let mut chart = ChartBuilder::on(&root)
        .caption(
            format!(
                "{name}: amplitude spectrum, {} window, Δf = {:.3} Hz",
                r.spectrum.window, r.df_hz
            ),
            ("sans-serif", 18),
        )
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(80)
        .build_cartesian_2d(0.0..band, (lo..amax * 2.0).log_scale())?;
    chart
        .configure_mesh()
        .disable_x_mesh()
        .x_desc("frequency [Hz]")
        .y_desc(format!("amplitude [{unit}]"))
        .draw()?;
    // Mesh frequency and its harmonics in the band, a faint colour per mesh, named in the legend.
    for (i, (name, m)) in r.kinematics.meshes.iter().enumerate() {
        let col = Palette99::pick(i).mix(0.3);
        let harmonics: Vec<f64> = (1..)
            .map(|h| h as f64 * m.mesh_frequency_hz)
            .take_while(|&f| f <= band)
            .collect();
        let mut drawn = None;
        for &f in &harmonics {
            drawn = Some(chart.draw_series(LineSeries::new([(f, lo), (f, amax * 2.0)], col))?);
        }
        if let Some(series) = drawn {
            series
                .label(format!(
                    "{name} mesh frequency {:.0} Hz and harmonics",
                    m.mesh_frequency_hz
                ))
                .legend(move |(x, y)| PathElement::new([(x, y), (x + 16, y)], col));
        }
    }
    for &c in &sel {
        let col = color(c, r.data.len());
        let s = &r.data[c].spectra[k];
        chart
            .draw_series(LineSeries::new(
                s.iter()
                    .enumerate()
                    .skip(1)
                    .map(|(i, &a)| (i as f64 * r.df_hz, a.max(lo))),
                col,
            ))?
            .label(r.cases[c].name.clone())
            .legend(move |(x, y)| PathElement::new([(x, y), (x + 16, y)], col));
    }
    legend(&mut chart)?;
    root.present()?;
    Ok(())
}

fn time(r: &ResponseReport, k: usize, out: &mut String) -> R {
    let (name, unit) = &r.signals[k];
    let (lo, hi) = padded_range(r.data.iter().flat_map(|d| &d.time_rev[k]), |_| 1.0);
    let root = SVGBackend::with_string(out, (1200, 600)).into_drawing_area();
    root.fill(&WHITE)?;
    let mut chart = ChartBuilder::on(&root)
        .caption(
            format!(
                "{name} over one revolution of {} (mean removed)",
                r.spectrum.tsa_gear
            ),
            ("sans-serif", 18),
        )
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(80)
        .build_cartesian_2d(0.0..360.0, lo..hi)?;
    chart
        .configure_mesh()
        .x_desc(format!("{} angle [deg]", r.spectrum.tsa_gear))
        .y_desc(format!("{name} [{unit}]"))
        .draw()?;
    revolution_lines(&mut chart, r, |c| &r.data[c].time_rev[k])?;
    legend(&mut chart)?;
    root.present()?;
    Ok(())
}

fn stiffness(r: &ResponseReport, out: &mut String) -> R {
    let meshes = mesh_model_order(r);
    let rows = meshes.len().max(1);
    let root = SVGBackend::with_string(out, (1200, 380 * rows as u32)).into_drawing_area();
    root.fill(&WHITE)?;
    for (j, area) in root
        .split_evenly((rows, 1))
        .iter()
        .enumerate()
        .take(meshes.len())
    {
        let (lo, hi) = padded_range(r.data.iter().flat_map(|d| &d.stiffness_over_rev[j]), |lo| {
            0.01 * lo.abs().max(1.0)
        });
        let src = &r.cases[r.cases.len() - 1].meshes[&meshes[j]].source;
        let mut chart = ChartBuilder::on(area)
            .caption(
                format!(
                    "{} mesh stiffness over one revolution of {} ({})",
                    meshes[j],
                    r.settings.input_gear,
                    if src.starts_with("constant") {
                        "constant: no curve"
                    } else {
                        "from stiffness.json"
                    }
                ),
                ("sans-serif", 16),
            )
            .margin(10)
            .x_label_area_size(36)
            .y_label_area_size(90)
            .build_cartesian_2d(0.0..360.0, lo..hi)?;
        chart
            .configure_mesh()
            .x_desc(format!("{} angle [deg]", r.settings.input_gear))
            .y_desc("k along the line of action [N/m]")
            .y_label_formatter(&|v| format!("{v:.3e}"))
            .draw()?;
        revolution_lines(&mut chart, r, |c| &r.data[c].stiffness_over_rev[j])?;
        legend(&mut chart)?;
    }
    root.present()?;
    Ok(())
}

fn indicators(r: &ResponseReport, signal: &str, out: &mut String) -> R {
    let Some(per) = r.crack_sweep.indicators.get(signal) else {
        return Ok(());
    };
    let depths_mm: Vec<f64> = r
        .crack_sweep
        .crack_depth_m
        .iter()
        .map(|d| d * 1e3)
        .collect();
    let dmax = depths_mm.iter().copied().fold(0.0, f64::max).max(1e-3);
    let names: Vec<&String> = per.keys().collect();
    let root = SVGBackend::with_string(out, (1200, 700)).into_drawing_area();
    root.fill(&WHITE)?;
    let areas = root.split_evenly((2, 4));
    for (area, name) in areas.iter().zip(&names) {
        let v = &per[*name];
        let pts: Vec<(f64, f64)> = depths_mm
            .iter()
            .zip(v)
            .filter_map(|(d, x)| x.map(|x| (*d, x)))
            .collect();
        let (mut lo, mut hi) = pts
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), p| {
                (a.min(p.1), b.max(p.1))
            });
        if hi.partial_cmp(&lo) != Some(std::cmp::Ordering::Greater) {
            let m = if lo.is_finite() {
                lo.abs().max(1e-30)
            } else {
                1.0
            };
            lo = if lo.is_finite() { lo - 0.05 * m } else { 0.0 };
            hi = if hi.is_finite() { hi + 0.05 * m } else { 1.0 };
        }
        let pad = 0.08 * (hi - lo);
        let mut chart = ChartBuilder::on(area)
            .caption(name.as_str(), ("sans-serif", 15))
            .margin(8)
            .x_label_area_size(30)
            .y_label_area_size(70)
            .build_cartesian_2d(-0.02 * dmax..1.02 * dmax, (lo - pad)..(hi + pad))?;
        chart
            .configure_mesh()
            .x_desc("crack depth [mm]")
            .y_label_formatter(&|v| format!("{v:.3e}"))
            .draw()?;
        chart.draw_series(LineSeries::new(pts.iter().copied(), BLUE))?;
        chart.draw_series(pts.iter().map(|&p| Circle::new(p, 4, BLUE.filled())))?;
    }
    if let Some(a) = areas.last() {
        a.draw(&Text::new(
            format!("{signal}: indicators against crack depth"),
            (10, 20),
            ("sans-serif", 16),
        ))?;
    }
    root.present()?;
    Ok(())
}

/// Write the plots; returns the file names.
pub fn write_all(r: &ResponseReport, dir: &Path) -> Result<Vec<String>, LpmError> {
    let wrap = |name: &str, e: Box<dyn Error>| LpmError::Io {
        path: dir.join(name).display().to_string(),
        message: e.to_string(),
    };
    let mut files = Vec::new();
    for sig in &r.settings.monitor_signals {
        let Some(k) = r.signals.iter().position(|(n, _)| n == sig) else {
            continue;
        };
        let f = format!("spectrum_{sig}.svg");
        write_svg(&dir.join(&f), |s| spectrum(r, k, s)).map_err(|e| wrap(&f, e))?;
        files.push(f);
        let f = format!("time_{sig}.svg");
        write_svg(&dir.join(&f), |s| time(r, k, s)).map_err(|e| wrap(&f, e))?;
        files.push(f);
        let f = format!("indicators_{sig}.svg");
        write_svg(&dir.join(&f), |s| indicators(r, sig, s)).map_err(|e| wrap(&f, e))?;
        files.push(f);
    }
    write_svg(&dir.join("mesh_stiffness.svg"), |s| stiffness(r, s))
        .map_err(|e| wrap("mesh_stiffness.svg", e))?;
    files.push("mesh_stiffness.svg".into());
    Ok(files)
}
