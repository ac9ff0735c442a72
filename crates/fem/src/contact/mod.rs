//! Frictionless unilateral contact in 2-D (plane strain / stress), node-to-segment, solved ON
//! the FE model by condensation to the contact DOFs and an active-set method.
//!
//! Kinematics (small displacements, geometry of the undeformed state): every node s of the
//! *slave* group (lines) is projected on the closest segment of the *master* group (line2 or
//! line3, possibly of another body and another mesh density: the faces need not match), at
//! parameter ξ with shape values N_a(ξ), outward master normal n (away from the master's solid)
//! and initial gap g0 = (x_s − x(ξ))·n. The linearised gap is
//! `g = g0 + (u_s − Σ_a N_a u_a)·n = g0 + B u`, and the contact force λ ≥ 0 (N, over the
//! thickness) acts as `f_c = Bᵀ λ` (λ n on the slave node, −λ N_a n on the master nodes).
//!
//! Solve (factor once): with the model's factor, `u = u0 + X λ` where u0 solves the external
//! load and `X = K⁻¹ Bᵀ` is computed by one multi-right-hand-side solve (one column per slave
//! node). The compliance `C = B X` (n_c × n_c, SPD when every body is supported) turns the
//! problem into the small LCP `g = g_f + C λ ≥ 0, λ ≥ 0, λ·g = 0`, g_f = g0 + B u0, solved by
//! an active-set iteration (remove the contacts with λ < 0, else add the penetrating ones; each
//! step a dense Cholesky of C_AA, `active_set`). The full field is then `u0 + X λ`.
//! Every body must be held without the contact (e.g. displacement control of a pressed body):
//! a floating body makes K singular and [`crate::factorize`] reports it.
//!
//! Floating bodies ([`solve_contact_floating`]): a body held only by contacts (a roller between
//! two raceways, a ring loaded by a force) is held in the FE model at one point (by the caller:
//! a fixed node or a fixed coupling reference, plus whatever stops its rotation), and its rigid
//! translation t_b (2 unknowns) is added to the contact problem with the body's equilibrium:
//! `g = g_f + C λ + G t ≥ 0`, `Gᵀ λ + F = 0`, with `G[i, b] = +n_i` when the slave node of
//! contact i is on body b, `−n_i` when its master segment is, and F_b the external force on b
//! (whose FE load path then ends at the held point and does not enter u0). Each active set
//! is solved through the Schur complement of C_AA, t = 0 in the directions no active contact
//! fixes (a roller with no or one active contact, whose tangential position a cage would keep)
//! and a load with a component there moving the bodies until a contact closes
//! (`active_set`).
//! The held point's reaction is then zero up to round-off: the rigid motion is exact for the
//! frictionless, radially acting contacts of round bodies.
//!
//! Formulation ([`ContactSettings::formulation`]): node-to-segment above is the default (the
//! bearings and the Hertz test use it). Single-pass node-to-segment does not pass the patch
//! test: on two blocks pressed through a flat non-matching interface (tests/contact_patch.rs)
//! the nodal pressures scatter by 4.05 % rms, 12.7 % worst, and the total force is 1.1e-4 off.
//! [`ContactFormulation::Mortar`] replaces each row by the slave node's weighted gap
//! (segment-to-segment, `mortar`; Puso & Laursen 2004, Wriggers 2006 ch. 8): the same blocks
//! then carry the uniform pressure to round-off (1.5e-13 worst, total force 2e-16). Every row
//! is a list of (node, coefficient) pairs, so the condensation, the active set and the
//! floating bodies' G (the rigid translation's effect on the row: the sum of its coefficients
//! on the body's nodes) are shared by both formulations; node-to-segment's rows, G and forces
//! are computed exactly as before the option existed (bit-identical results).
//!
//! Where each part is: `node_to_segment.rs` (projection, master normals, the rows of the
//! default formulation), `mortar.rs` (the weighted gaps), `condensed.rs` (C, g_f, G and the full
//! field from λ), `active_set.rs` (the iteration, and [`solve_lcp`], the same iteration for any
//! dense SPD LCP `w = A z + q`).

mod active_set;
mod condensed;
mod mortar;
mod node_to_segment;

pub use active_set::{solve_lcp, LcpSettings, LcpSolution};

use crate::assembly::System;
use crate::error::FemError;
use crate::loads::LoadCase;
use crate::model::Model;
use crate::solver::Factor;
use condensed::Condensed;

/// A slave group pressed against a master group.
#[derive(Clone, Debug)]
pub struct ContactPair {
    /// Line group whose nodes may not penetrate (the finer side, ideally).
    pub slave: String,
    /// Line group of segments they press on.
    pub master: String,
    /// Largest initial gap (m) for which a slave node is kept as a potential contact.
    pub search_distance: f64,
}

/// A body held only by contacts: its nodes (a surface group) and how it may translate (its
/// external forces are given per load set to [`solve_contact_floating`]).
#[derive(Clone, Debug)]
pub struct FloatingBody {
    /// Surface group of the body (its nodes move with its rigid translation).
    pub group: String,
    /// `None`: the body translates in x and y. `Some(d)`: only along the unit vector d, the
    /// other direction held by a guide whose reaction balances the force component across d
    /// (a roller in its cage moves radially; its contact forces, normal to the raceways at
    /// the nodes around the contact line, have a tangential resultant of relative order a/R
    /// that only the cage can take in a frictionless model).
    pub guide: Option<[f64; 2]>,
}

/// How the gap of a contact is measured (see the module doc).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum ContactFormulation {
    /// Each slave node projected on the master: its gap (single pass, the default).
    #[default]
    NodeToSegment,
    /// Each slave node's weighted (mortar) gap over its segments (`contact/mortar.rs`): passes the
    /// patch test.
    Mortar,
}

/// Settings of the contact solve.
#[derive(Clone, Copy, Debug)]
pub struct ContactSettings {
    /// Maximum active-set iterations.
    pub max_iterations: usize,
    /// Penetration tolerated, relative to the largest |free gap| (and absolute floor 1e-15 m).
    pub gap_tolerance: f64,
    /// The gap's formulation, for every pair.
    pub formulation: ContactFormulation,
}

impl Default for ContactSettings {
    fn default() -> Self {
        ContactSettings {
            max_iterations: 200,
            gap_tolerance: 1e-9,
            formulation: ContactFormulation::NodeToSegment,
        }
    }
}

/// One potential contact: a slave node and its master projection (node-to-segment), or its
/// weighted gap over its slave segments (mortar: gap, normal and force are then the weighted
/// means of `mortar`).
#[derive(Clone, Debug)]
pub struct ContactPoint {
    /// Slave node index.
    pub node: usize,
    /// Its position (m).
    pub x: [f64; 3],
    /// Master outward normal (mortar: the unit N_i-weighted mean over the node's segments).
    pub normal: [f64; 2],
    /// Initial gap (m).
    pub gap0: f64,
    /// Final gap (m), ≥ 0 up to the tolerance.
    pub gap: f64,
    /// Contact force (N, over the thickness), ≥ 0.
    pub force: f64,
    /// In the final active set (gap closed; its force may be zero).
    pub active: bool,
    /// Contact pressure (Pa): force over the node's consistent slave area `∫ N_i ds · t`.
    pub pressure: f64,
    /// The row of B: `gap = gap0 + Σ c · u_k` over (node k, c), slave nodes first.
    row: Vec<(usize, [f64; 2])>,
    /// The force on the slave side per unit force λ (the sum of the row's slave entries).
    resultant: [f64; 2],
    /// A mortar row (G from the row's coefficients) or node-to-segment (row[0] the slave node).
    mortar: bool,
}

/// The contact solution.
#[derive(Clone, Debug)]
pub struct ContactSolution {
    /// Full displacement vector.
    pub u: Vec<f64>,
    /// Every potential contact.
    pub points: Vec<ContactPoint>,
    /// Active-set iterations used.
    pub iterations: usize,
    /// Number of active contacts.
    pub active: usize,
    /// Sum of contact forces on the slave side (N).
    pub total_force: [f64; 2],
    /// Rigid translation of each floating body (m).
    pub translations: Vec<[f64; 2]>,
}

/// How [`contact_compliance`] solves `K X = Bᵀ`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CondensationSolve {
    /// Blocks of 16 right-hand sides interleaved, skipping the parts of L they do not reach
    /// (`condensed.rs`; faer's path for a supernodal factor): what the contact solves use.
    Interleaved,
    /// faer's multi-right-hand-side solve of the whole factor (the reference).
    Faer,
}

/// The candidate contact points of `pairs` and their compliance `C = B K⁻¹ Bᵀ` (m/N, n_c × n_c,
/// before symmetrisation: column j from the solve of contact j's row), as the contact solves
/// condense it. Both [`CondensationSolve`]s perform each column's arithmetic in the same order,
/// so they agree to the last bit (`tests/contact_condensation.rs`).
pub fn contact_compliance(
    model: &Model,
    system: &System,
    factor: &Factor,
    pairs: &[ContactPair],
    formulation: ContactFormulation,
    how: CondensationSolve,
) -> Result<(Vec<ContactPoint>, nalgebra::DMatrix<f64>), FemError> {
    let points = condensed::contact_points(model, pairs, formulation)?;
    let rows: Vec<Vec<(usize, f64)>> = points.iter().map(|c| condensed::b_row(model, c)).collect();
    let cm = condensed::compliance(system, factor, &rows, how);
    Ok((points, cm))
}

/// Solves the load case with frictionless contact on `pairs` (see the module doc).
pub fn solve_contact(
    model: &Model,
    system: &System,
    factor: &Factor,
    case: &LoadCase,
    pairs: &[ContactPair],
    settings: ContactSettings,
) -> Result<ContactSolution, FemError> {
    let c = Condensed::new(
        model,
        system,
        factor,
        case,
        pairs,
        &[],
        settings.formulation,
    )?;
    c.solve(&[], settings, None)
}

/// [`solve_contact`] with floating bodies (see the module doc), for several sets of external
/// forces on them (one solution per set) from one condensation.
// The FE system (model, system, factor, case), the contact definition (pairs, bodies), the load
// sets and the settings are all distinct inputs; bundling them would only hide that.
#[allow(clippy::too_many_arguments)]
pub fn solve_contact_floating(
    model: &Model,
    system: &System,
    factor: &Factor,
    case: &LoadCase,
    pairs: &[ContactPair],
    bodies: &[FloatingBody],
    forces: &[Vec<[f64; 2]>],
    settings: ContactSettings,
) -> Result<Vec<ContactSolution>, FemError> {
    let c = Condensed::new(
        model,
        system,
        factor,
        case,
        pairs,
        bodies,
        settings.formulation,
    )?;
    // Each set starts from the previous one's active set (the sets of a load table are close).
    let mut out: Vec<ContactSolution> = Vec::with_capacity(forces.len());
    for f in forces {
        if f.len() != bodies.len() {
            return Err(FemError::Input(format!(
                "contact: {} forces given for {} floating bodies",
                f.len(),
                bodies.len()
            )));
        }
        let start: Option<Vec<bool>> = out
            .last()
            .map(|s| s.points.iter().map(|p| p.active).collect());
        out.push(c.solve(f, settings, start.as_deref())?);
    }
    Ok(out)
}
