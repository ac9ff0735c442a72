//! SVG plots of a [`ModalReport`]: mass-weighted mode shapes per DOF, strain-energy distribution,
//! interference (Campbell) diagram. Every category axis labels every category, modes are named
//! by [`ModeOut::label`](crate::report::ModeOut::label), the heat map has a colour bar and every
//! line its name.
//!
//! Shapes are plotted as `sign(q_d)·√(kinetic share_d) = √m_d·q_d` (mass-normalized modes), which
//! puts metres and radians on one dimensionless axis and keeps Σ bar² = 1.

use crate::error::LpmError;
use crate::report::ModalReport;
use plotters::prelude::*;
use std::error::Error;
use std::path::Path;

type R = Result<(), Box<dyn Error>>;

/// Draws an SVG with `draw` (into a `String`, `SVGBackend::with_string`) and writes it to `path`
/// atomically ([`gearfe_stiffness::write_atomic`]): a plot file is the old one or the whole new
/// one, never half drawn.
pub fn write_svg(path: &Path, draw: impl FnOnce(&mut String) -> R) -> R {
    let mut svg = String::new();
    draw(&mut svg)?;
    gearfe_stiffness::write_atomic(path, svg.as_bytes())?;
    Ok(())
}

/// Font size of axis labels in these plots (px).
const LABEL_PX: u32 = 12;

/// Width of `text` at `LABEL_PX` in a sans-serif font, a generous estimate (px).
pub fn text_width(text: &str) -> u32 {
    (text.chars().count() as u32 * LABEL_PX * 6).div_ceil(10) + 8
}

/// The label of a category axis at position `x`: category `i` is centred on `x = i` of the axis
/// `-0.5..n-0.5`, and between categories the label is empty. Asking plotters for `n + 1` labels
/// on that axis puts a tick on every integer, so every category is labelled.
pub fn category_label(labels: &[String], x: f64) -> String {
    let i = x.round();
    if (x - i).abs() > 1e-6 || i < 0.0 {
        return String::new();
    }
    labels.get(i as usize).cloned().unwrap_or_default()
}

/// The heat-map colour of a share in [0, 1]: white (0) to blue (1).
fn share_colour(v: f64) -> RGBColor {
    let shade = (255.0 * (1.0 - v.clamp(0.0, 1.0))) as u8;
    RGBColor(shade, shade, 255)
}

fn shapes(r: &ModalReport, out: &mut String) -> R {
    let n = r.dofs.len();
    let cols = 3;
    let rows = r.modes.len().div_ceil(cols);
    let dofs: Vec<String> = r.dofs.iter().map(|d| d.label.clone()).collect();
    let root = SVGBackend::with_string(out, (1200, 40 + 260 * rows as u32)).into_drawing_area();
    root.fill(&WHITE)?;
    let root = root.titled(
        "mass-weighted mode shapes √m·q (blue: x, y translation; red: θ rotation)",
        ("sans-serif", 16),
    )?;
    for (area, m) in root.split_evenly((rows, cols)).iter().zip(&r.modes) {
        let mut chart = ChartBuilder::on(area)
            .caption(m.label(), ("sans-serif", 13))
            .margin(6)
            .x_label_area_size(28)
            .y_label_area_size(34)
            .build_cartesian_2d(-0.5..n as f64 - 0.5, -1.0..1.0)?;
        chart
            .configure_mesh()
            .disable_x_mesh()
            .x_labels(n + 1)
            .x_label_formatter(&|x| category_label(&dofs, *x))
            .y_desc("√m·q")
            .draw()?;
        chart.draw_series((0..n).map(|d| {
            let share = m
                .energy_share
                .kinetic
                .get(&r.dofs[d].label)
                .copied()
                .unwrap_or(0.0);
            let v = share.max(0.0).sqrt() * m.shape[d].signum();
            let color = if r.dofs[d].unit == "rad" { RED } else { BLUE };
            Rectangle::new(
                [(d as f64 - 0.35, 0.0), (d as f64 + 0.35, v)],
                color.filled(),
            )
        }))?;
    }
    root.present()?;
    Ok(())
}

/// A vertical colour bar for [`share_colour`] from 0 (bottom) to 1 (top), titled `desc`.
fn colour_bar(area: &DrawingArea<SVGBackend, plotters::coord::Shift>, desc: &str) -> R {
    let mut bar = ChartBuilder::on(area)
        .margin_top(40)
        .margin_bottom(70)
        .margin_right(10)
        .y_label_area_size(0)
        .right_y_label_area_size(40)
        .build_cartesian_2d(0.0..1.0, 0.0..1.0)?;
    bar.configure_mesh()
        .disable_mesh()
        .disable_x_axis()
        .y_labels(6)
        .y_label_formatter(&|v| format!("{v:.1}"))
        .y_desc(desc)
        .draw()?;
    let steps = 50;
    bar.draw_series((0..steps).map(|i| {
        let (a, b) = (i as f64 / steps as f64, (i + 1) as f64 / steps as f64);
        Rectangle::new([(0.0, a), (1.0, b)], share_colour(0.5 * (a + b)).filled())
    }))?;
    bar.draw_series(std::iter::once(Rectangle::new(
        [(0.0, 0.0), (1.0, 1.0)],
        BLACK.stroke_width(1),
    )))?;
    Ok(())
}

fn energy(r: &ModalReport, out: &mut String) -> R {
    let springs: Vec<String> = r
        .modes
        .first()
        .map(|m| m.energy_share.strain.keys().cloned().collect())
        .unwrap_or_default();
    let modes: Vec<String> = r.modes.iter().map(|m| m.label()).collect();
    let (ns, nm) = (springs.len().max(1), r.modes.len().max(1));
    let col_w = springs
        .iter()
        .map(|s| text_width(s))
        .max()
        .unwrap_or(0)
        .max(70);
    let y_area = modes
        .iter()
        .map(|m| text_width(m))
        .max()
        .unwrap_or(0)
        .max(90);
    let bar_w = 110;
    let width = y_area + 40 + col_w * ns as u32 + bar_w;
    let root = SVGBackend::with_string(out, (width, 140 + 40 * nm as u32)).into_drawing_area();
    root.fill(&WHITE)?;
    let (map, bar) = root.split_horizontally(width - bar_w);
    let mut chart = ChartBuilder::on(&map)
        .caption(
            "strain-energy share per mode and spring",
            ("sans-serif", 16),
        )
        .margin(10)
        .x_label_area_size(50)
        .y_label_area_size(y_area)
        .build_cartesian_2d(-0.5..ns as f64 - 0.5, -0.5..nm as f64 - 0.5)?;
    chart
        .configure_mesh()
        .disable_mesh()
        .x_labels(ns + 1)
        .y_labels(nm + 1)
        .label_style(("sans-serif", LABEL_PX))
        .x_label_formatter(&|x| category_label(&springs, *x))
        .y_label_formatter(&|y| category_label(&modes, *y))
        .x_desc("spring")
        .draw()?;
    for (i, m) in r.modes.iter().enumerate() {
        chart.draw_series(springs.iter().enumerate().map(|(j, s)| {
            let v = m.energy_share.strain.get(s).copied().unwrap_or(0.0);
            let (x, y) = (j as f64, i as f64);
            Rectangle::new(
                [(x - 0.5, y - 0.5), (x + 0.5, y + 0.5)],
                share_colour(v).filled(),
            )
        }))?;
    }
    colour_bar(&bar, "strain-energy share")?;
    root.present()?;
    Ok(())
}

fn campbell(r: &ModalReport, out: &mut String) -> R {
    let Some(c) = &r.campbell else { return Ok(()) };
    let (lo, hi) = (
        c.speed_rpm.first().copied().unwrap_or(0.0),
        c.speed_rpm.last().copied().unwrap_or(1.0),
    );
    let fmax = c
        .natural_frequencies_hz
        .iter()
        .fold(1.0_f64, |a, &b| a.max(b))
        * 1.15;
    let (w, h) = (1000, 700);
    let root = SVGBackend::with_string(out, (w, h)).into_drawing_area();
    root.fill(&WHITE)?;
    let mut chart = ChartBuilder::on(&root)
        .caption(
            format!("interference diagram (speed of {})", c.reference_gear),
            ("sans-serif", 18),
        )
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(60)
        .build_cartesian_2d(lo..hi, 0.0..fmax)?;
    chart
        .configure_mesh()
        .x_desc("speed [rpm]")
        .y_desc("frequency [Hz]")
        .draw()?;
    // Natural frequencies: a grey line each, named at its left end; a name that would overlap
    // the previous one (closer than one label height) moves to the middle of the line.
    let px_per_hz = f64::from(h - 100) / fmax;
    let mut last: Option<(f64, bool)> = None;
    for (i, &f) in c.natural_frequencies_hz.iter().enumerate() {
        if f <= 0.0 {
            continue;
        }
        chart.draw_series(LineSeries::new([(lo, f), (hi, f)], BLACK.mix(0.4)))?;
        let name = r
            .modes
            .get(i)
            .map(|m| m.label())
            .unwrap_or_else(|| format!("mode {} · {f:.0} Hz", i + 1));
        let shifted = match last {
            Some((g, s)) if (f - g) * px_per_hz < 14.0 => !s,
            _ => false,
        };
        last = Some((f, shifted));
        let x = if shifted {
            lo + 0.5 * (hi - lo)
        } else {
            lo + 0.01 * (hi - lo)
        };
        chart.draw_series(std::iter::once(Text::new(
            name,
            (x, f),
            ("sans-serif", 11).into_font().color(&BLACK.mix(0.7)).pos(
                plotters::style::text_anchor::Pos::new(
                    plotters::style::text_anchor::HPos::Left,
                    plotters::style::text_anchor::VPos::Bottom,
                ),
            ),
        )))?;
    }
    for (i, e) in c.excitations.iter().enumerate() {
        let color = Palette99::pick(i).to_rgba();
        chart
            .draw_series(LineSeries::new(
                c.speed_rpm.iter().map(|&n| (n, e.hz_per_rpm * n)),
                color,
            ))?
            .label(e.name.clone())
            .legend(move |(x, y)| PathElement::new([(x, y), (x + 16, y)], color));
    }
    chart
        .draw_series(
            c.crossings
                .iter()
                .map(|x| Circle::new((x.speed_rpm, x.frequency_hz), 4, RED.filled())),
        )?
        .label("crossing of an excitation with a natural frequency")
        .legend(|(x, y)| Circle::new((x + 8, y), 4, RED.filled()));
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .draw()?;
    root.present()?;
    Ok(())
}

/// Write `mode_shapes.svg`, `energy.svg` and (if present) `campbell.svg` into `dir`; returns the
/// number of files written.
pub fn write_all(r: &ModalReport, dir: &Path) -> Result<usize, LpmError> {
    let wrap = |name: &str, e: Box<dyn Error>| LpmError::Io {
        path: dir.join(name).display().to_string(),
        message: e.to_string(),
    };
    write_svg(&dir.join("mode_shapes.svg"), |s| shapes(r, s))
        .map_err(|e| wrap("mode_shapes.svg", e))?;
    write_svg(&dir.join("energy.svg"), |s| energy(r, s)).map_err(|e| wrap("energy.svg", e))?;
    let mut n = 2;
    if r.campbell.is_some() {
        write_svg(&dir.join("campbell.svg"), |s| campbell(r, s))
            .map_err(|e| wrap("campbell.svg", e))?;
        n += 1;
    }
    Ok(n)
}
