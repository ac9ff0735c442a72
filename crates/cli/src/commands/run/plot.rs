//! `frequencies.svg` of `gearfe run`: the eigenfrequencies three ways per mode (the LPM with the
//! paper's stiffnesses, with this run's FE stiffnesses, and Table 6's measured column), and
//! `stiffness_ratios.svg`: FE / paper and FE / analytical for every stiffness, on a log axis.

use gearfe_lpm::plot::{category_label, text_width, write_svg};
use plotters::prelude::*;
use std::error::Error;
use std::path::Path;

type R = Result<(), Box<dyn Error>>;

/// One group of bars: its label and (series name, value) pairs.
pub struct Group {
    pub label: String,
    pub values: Vec<Option<f64>>,
}

const COLORS: [RGBColor; 3] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(0, 0, 0),
];

/// Grouped bars, one group per label, one bar per series; `log` for a log10 y axis.
pub fn grouped_bars(
    path: &Path,
    title: &str,
    y_desc: &str,
    series: &[&str],
    groups: &[Group],
    log: bool,
) -> R {
    write_svg(path, |out| {
        draw_bars(out, title, y_desc, series, groups, log)
    })
}

/// [`grouped_bars`] drawn into `out`.
fn draw_bars(
    out: &mut String,
    title: &str,
    y_desc: &str,
    series: &[&str],
    groups: &[Group],
    log: bool,
) -> R {
    let vals: Vec<f64> = groups
        .iter()
        .flat_map(|g| g.values.iter().flatten().copied())
        .filter(|v| v.is_finite() && *v > 0.0)
        .collect();
    let (lo, hi) = vals
        .iter()
        .fold((f64::MAX, f64::MIN), |(l, h), &v| (l.min(v), h.max(v)));
    if vals.is_empty() {
        return Err("nothing to plot".into());
    }
    let t = |v: f64| if log { v.log10() } else { v };
    let (y0, y1) = if log {
        (lo.log10().floor(), hi.log10().ceil())
    } else {
        (0.0, hi * 1.08)
    };
    let labels: Vec<String> = groups.iter().map(|g| g.label.clone()).collect();
    let width = 160 + 60 * groups.len() as u32;
    // Labels wider than a group are written downwards from their tick.
    let widest = labels.iter().map(|l| text_width(l)).max().unwrap_or(0);
    let rotate = widest > 60;
    let label_area = if rotate { widest + 12 } else { 40 };
    let root = SVGBackend::with_string(out, (width.max(640), 380 + label_area)).into_drawing_area();
    root.fill(&WHITE)?;
    let label_style = if rotate {
        ("sans-serif", 12)
            .into_font()
            .transform(FontTransform::Rotate90)
    } else {
        ("sans-serif", 12).into_font()
    };
    let mut chart = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 16))
        .margin(12)
        .x_label_area_size(label_area)
        .y_label_area_size(70)
        // Group i is centred on x = i, so the integer ticks fall under the groups.
        .build_cartesian_2d(-0.5..groups.len() as f64 - 0.5, y0..y1)?;
    chart
        .configure_mesh()
        .disable_x_mesh()
        .x_labels(groups.len() + 1)
        .x_label_style(label_style)
        .x_label_formatter(&|x| category_label(&labels, *x))
        .y_labels(if log { (y1 - y0) as usize + 1 } else { 10 })
        .y_label_formatter(&|y| {
            if !log {
                format!("{y:.0}")
            } else if (y - y.round()).abs() < 1e-6 {
                format!("1e{:.0}", y.round())
            } else {
                String::new()
            }
        })
        .y_desc(y_desc)
        .draw()?;
    let n = series.len() as f64;
    // Log axis: bars grow from 1 (up: larger, down: smaller).
    let base = if log { 0.0f64.clamp(y0, y1) } else { 0.0 };
    for (s, name) in series.iter().enumerate() {
        let color = COLORS[s % COLORS.len()];
        // (left edge, top) of each bar of this series.
        let bars: Vec<(f64, f64)> = groups
            .iter()
            .enumerate()
            .filter_map(|(i, g)| {
                let v = (*g.values.get(s)?)?;
                (v.is_finite() && v > 0.0).then(|| (i as f64 - 0.4 + 0.8 * s as f64 / n, t(v)))
            })
            .collect();
        let w = 0.8 / n;
        chart
            .draw_series(
                bars.iter()
                    .map(|&(x0, top)| Rectangle::new([(x0, base), (x0 + w, top)], color.filled())),
            )?
            .label(*name)
            .legend(move |(x, y)| Rectangle::new([(x, y - 5), (x + 10, y + 5)], color.filled()));
        // A cap at each value, so that a ratio of exactly 1 still shows.
        chart.draw_series(bars.iter().map(|&(x0, top)| {
            PathElement::new(vec![(x0, top), (x0 + w, top)], color.stroke_width(3))
        }))?;
    }
    if log && y0 <= 0.0 && y1 >= 0.0 {
        chart.draw_series(LineSeries::new(
            [(-0.5, 0.0), (groups.len() as f64 - 0.5, 0.0)],
            BLACK.stroke_width(1),
        ))?;
    }
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .position(SeriesLabelPosition::UpperLeft)
        .draw()?;
    root.present()?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_group_label_and_series_is_drawn() {
        let groups: Vec<Group> = (0..11)
            .map(|i| Group {
                label: if i == 5 {
                    "mode 6 · 1234 Hz (stage2 mesh / torsional)".into()
                } else {
                    format!("g{i}")
                },
                values: vec![Some(10f64.powi(i - 3)), None, Some(1.0)],
            })
            .collect();
        let dir = std::env::temp_dir().join(format!("gearfe_plot_{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        for log in [false, true] {
            let f = dir.join(format!("bars_{log}.svg"));
            grouped_bars(&f, "t", "y", &["a", "b", "c"], &groups, log).unwrap();
            let svg = std::fs::read_to_string(&f).unwrap();
            for g in &groups {
                assert!(
                    svg.contains(&format!("\n{}\n", g.label)),
                    "{} in {f:?}",
                    g.label
                );
            }
            for s in ["a", "b", "c"] {
                assert!(svg.contains(&format!("\n{s}\n")), "legend {s}");
            }
            if log {
                assert!(
                    svg.contains("\n1e-3\n") && svg.contains("\n1e7\n"),
                    "decade labels"
                );
            }
        }
        let empty = [Group {
            label: "x".into(),
            values: vec![None],
        }];
        assert!(grouped_bars(&dir.join("e.svg"), "t", "y", &["a"], &empty, true).is_err());
    }
}
