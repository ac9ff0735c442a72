//! SVG plots of `gearfe stiffness`: tooth stiffness against roll angle for both gears, and the
//! mesh stiffness over one pinion revolution (independent pairs, eqs 23–24, and with load
//! sharing).

use gearfe_gear::fe::cracked::CrackedMeshStiffness;
use gearfe_gear::fe::stage::StageStiffness;
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;
use std::error::Error;
use std::path::Path;

type R = Result<(), Box<dyn Error>>;

fn range(v: impl Iterator<Item = f64>) -> (f64, f64) {
    let (lo, hi) = v.fold((f64::MAX, f64::MIN), |(l, h), x| (l.min(x), h.max(x)));
    let pad = 0.05 * (hi - lo).max(1e-30);
    (lo - pad, hi + pad)
}

/// The coordinate system of the plots.
type Chart<'a, DB> = ChartContext<'a, DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

/// A chart with the project's margins and a stiffness y axis.
fn chart<'a, DB: DrawingBackend>(
    root: &'a DrawingArea<DB, plotters::coord::Shift>,
    caption: String,
    x: std::ops::Range<f64>,
    y: std::ops::Range<f64>,
    x_desc: &str,
) -> Result<Chart<'a, DB>, String> {
    let mut c = ChartBuilder::on(root)
        .caption(caption, ("sans-serif", 18))
        .margin(10)
        .x_label_area_size(40)
        .y_label_area_size(80)
        .build_cartesian_2d(x, y)
        .map_err(|e| e.to_string())?;
    c.configure_mesh()
        .x_desc(x_desc)
        .y_desc("k (N/m)")
        .y_label_formatter(&|v| format!("{v:.2e}"))
        .draw()
        .map_err(|e| e.to_string())?;
    Ok(c)
}

/// A labelled line of `points` in `color`.
fn line<'a, DB: DrawingBackend + 'a>(
    c: &mut Chart<'a, DB>,
    points: Vec<(f64, f64)>,
    color: RGBColor,
    label: &str,
) -> Result<(), String> {
    c.draw_series(LineSeries::new(points, color.stroke_width(2)))
        .map_err(|e| e.to_string())?
        .label(label)
        .legend(move |(x, y)| PathElement::new([(x, y), (x + 20, y)], color));
    Ok(())
}

/// The legend box.
fn legend<'a, DB: DrawingBackend + 'a>(c: &mut Chart<'a, DB>) -> Result<(), String> {
    c.configure_series_labels()
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .draw()
        .map_err(|e| e.to_string())
}

/// `tooth_stiffness.svg`: k (N/m) of pinion and wheel teeth over their roll angles.
pub fn teeth(s: &StageStiffness, path: &Path) -> R {
    gearfe_lpm::plot::write_svg(path, |out| {
        let root = SVGBackend::with_string(out, (900, 500)).into_drawing_area();
        root.fill(&WHITE)?;
        let pts: Vec<Vec<(f64, f64)>> = s
            .teeth
            .iter()
            .map(|t| {
                t.positions
                    .iter()
                    .map(|p| (p.roll_angle_deg, p.k_n_per_m))
                    .collect()
            })
            .collect();
        let (x0, x1) = range(pts.iter().flatten().map(|p| p.0));
        let (y0, y1) = range(pts.iter().flatten().map(|p| p.1));
        let caption = format!("{}: FE tooth stiffness (no contact term)", s.stage);
        let mut c = chart(&root, caption, x0..x1, y0..y1, "roll angle (deg)")?;
        for (i, (p, color)) in pts.iter().zip([BLUE, RED]).enumerate() {
            let name = if i == 0 { "pinion" } else { "wheel" };
            line(&mut c, p.clone(), color, name)?;
            c.draw_series(p.iter().map(|q| Circle::new(*q, 3, color.filled())))?;
        }
        legend(&mut c)?;
        root.present()?;
        Ok(())
    })
}

/// `mesh_stiffness.svg`: the mesh stiffness over one pinion revolution.
pub fn mesh(s: &StageStiffness, path: &Path) -> R {
    gearfe_lpm::plot::write_svg(path, |out| {
        let root = SVGBackend::with_string(out, (1100, 500)).into_drawing_area();
        root.fill(&WHITE)?;
        let a: Vec<(f64, f64)> = s
            .cycle
            .iter()
            .map(|c| (c.pinion_angle_deg, c.k_n_per_m))
            .collect();
        let b: Vec<(f64, f64)> = s
            .cycle
            .iter()
            .map(|c| (c.pinion_angle_deg, c.k_shared_n_per_m))
            .collect();
        let (y0, y1) = range(a.iter().chain(&b).map(|p| p.1));
        let caption = format!(
            "{}: mesh stiffness over one pinion revolution (ε_α = {:.3})",
            s.stage, s.contact_ratio
        );
        let mut c = chart(&root, caption, 0.0..360.0, y0..y1, "pinion angle (deg)")?;
        line(&mut c, a, BLUE, "independent pairs (eqs 23–24)")?;
        line(&mut c, b, RED, "load sharing through the rims")?;
        legend(&mut c)?;
        root.present()?;
        Ok(())
    })
}

/// Colours of the crack depths, shallow to deep.
const DEPTH_COLORS: [RGBColor; 6] = [
    RGBColor(0, 150, 0),
    RGBColor(230, 150, 0),
    RGBColor(200, 0, 200),
    RGBColor(220, 0, 0),
    RGBColor(120, 60, 0),
    RGBColor(0, 0, 0),
];

/// `cracked_mesh_stiffness.svg`: the mesh stiffness over one pinion revolution, healthy and with
/// the cracked pinion tooth at each depth (top), the same around the cracked tooth's contact
/// (middle), and the cracked tooth's stiffness over its roll angles (bottom).
pub fn cracked(s: &StageStiffness, cracked: &[CrackedMeshStiffness], path: &Path) -> R {
    gearfe_lpm::plot::write_svg(path, |out| {
        let root = SVGBackend::with_string(out, (1100, 1300)).into_drawing_area();
        root.fill(&WHITE)?;
        let panels = root.split_evenly((3, 1));
        let depth_label = |c: &CrackedMeshStiffness| {
            format!(
                "crack q = {:.1} mm (mean {:+.2} %)",
                c.tooth.crack_depth_m * 1e3,
                100.0
                    * (c.mean()
                        / s.stats(gearfe_gear::fe::stage::CycleCurve::IndependentPairs)
                            .mean_n_per_m
                        - 1.0)
            )
        };
        let curve = |cycle: &[gearfe_gear::fe::mesh_cycle::CyclePoint]| -> Vec<(f64, f64)> {
            cycle
                .iter()
                .map(|c| (c.pinion_angle_deg, c.k_n_per_m))
                .collect()
        };
        let all = || {
            s.cycle
                .iter()
                .chain(cracked.iter().flat_map(|c| c.cycle.iter()))
                .map(|c| c.k_n_per_m)
        };
        let (y0, y1) = range(all());
        // the cracked tooth's contact: it enters at cycle_tooth pitches and leaves ε_α pitches later
        let pitch = 360.0 / s.geometry.teeth[0].max(1) as f64;
        let entry = cracked
            .first()
            .map_or(0.0, |c| c.cycle_tooth as f64 * pitch);
        let (z0, z1) = (
            (entry - 0.5 * pitch).max(0.0),
            entry + (s.contact_ratio + 0.5) * pitch,
        );
        for (k, (panel, x)) in panels.iter().take(2).zip([0.0..360.0, z0..z1]).enumerate() {
            let caption = if k == 0 {
                format!(
                    "{}: mesh stiffness over one pinion revolution, one cracked pinion tooth",
                    s.stage
                )
            } else {
                "the same around the cracked tooth's contact".to_string()
            };
            let mut c = chart(panel, caption, x, y0..y1, "pinion angle (deg)")?;
            line(&mut c, curve(&s.cycle), BLUE, "healthy (eqs 23–24)")?;
            for (i, cr) in cracked.iter().enumerate() {
                line(
                    &mut c,
                    curve(&cr.cycle),
                    DEPTH_COLORS[i % DEPTH_COLORS.len()],
                    &depth_label(cr),
                )?;
            }
            legend(&mut c)?;
        }
        let tooth = |t: &gearfe_gear::fe::tooth::ToothStiffness| -> Vec<(f64, f64)> {
            t.positions
                .iter()
                .map(|p| (p.roll_angle_deg, p.k_n_per_m))
                .collect()
        };
        let pts: Vec<(f64, f64)> = tooth(&s.teeth[0])
            .into_iter()
            .chain(cracked.iter().flat_map(|c| tooth(&c.tooth.applied)))
            .collect();
        let (x0, x1) = range(pts.iter().map(|p| p.0));
        let (y0, y1) = range(pts.iter().map(|p| p.1));
        let mut c = chart(
            &panels[2],
            format!(
                "{}: pinion tooth stiffness, healthy and cracked (no contact term)",
                s.stage
            ),
            x0..x1,
            y0..y1,
            "roll angle (deg)",
        )?;
        line(&mut c, tooth(&s.teeth[0]), BLUE, "healthy")?;
        for (i, cr) in cracked.iter().enumerate() {
            line(
                &mut c,
                tooth(&cr.tooth.applied),
                DEPTH_COLORS[i % DEPTH_COLORS.len()],
                &format!("q = {:.1} mm", cr.tooth.crack_depth_m * 1e3),
            )?;
        }
        legend(&mut c)?;
        root.present()?;
        Ok(())
    })
}
