//! The memory a response run will need, estimated before the first case runs and refused when
//! it exceeds [`MEMORY_BUDGET_BYTES`]: a record of many revolutions at a fine step is gigabytes,
//! and an allocation that fails aborts the process instead of giving a message.
//!
//! Per case ([`super::DynamicModel::run_case`]): `N` steps per revolution (module docs of
//! [`super`], step 3), `S = record_revolutions · N` samples of each of the `3·gears + 2·meshes`
//! signals. The estimate counts, in 8-byte numbers, the record (`S` per signal), its spectrum
//! and its windowed copy (`S` each: an upper bound of what the analysis holds per signal), and
//! the stiffness over one revolution (`N` per mesh). Every case of a sweep is held until the
//! report is assembled, so the cases add up.

use super::DynamicModel;
use crate::error::LpmError;

/// The most memory a response run may plan for: 8 GiB, a third of the 24-GiB reference machine
/// (the default rig's response, six crack depths, needs well under 1 GiB).
pub const MEMORY_BUDGET_BYTES: f64 = 8.0 * 1024.0 * 1024.0 * 1024.0;

/// Estimated bytes of one case with `n_rev` steps per revolution (module docs).
pub fn case_bytes(dm: &DynamicModel, n_rev: usize) -> f64 {
    let signals = (3 * dm.model.gears.len() + 2 * dm.meshes.len()) as f64;
    let samples = dm.settings.record_revolutions as f64 * n_rev as f64;
    8.0 * (3.0 * samples * signals + n_rev as f64 * dm.meshes.len() as f64)
}

/// Checks that the cases `(crack depth m, speed rpm)` fit in [`MEMORY_BUDGET_BYTES`] together;
/// the error names the estimate, the steps per revolution and the settings that set them.
pub fn check(dm: &DynamicModel, cases: &[(f64, f64)]) -> Result<(), LpmError> {
    let mut total = 0.0;
    let mut finest = 0;
    for &(depth_m, speed_rpm) in cases {
        let ex = dm.excitations(depth_m)?;
        let (n_rev, _) = dm.steps_per_revolution(&ex, speed_rpm)?;
        finest = finest.max(n_rev);
        total += case_bytes(dm, n_rev);
    }
    if total.is_finite() && total <= MEMORY_BUDGET_BYTES {
        return Ok(());
    }
    Err(LpmError::Request(format!(
        "the response would need about {:.1} GiB ({} case(s), up to {finest} steps per \
         revolution, response.record_revolutions = {}, response.steps_per_period = {}), more \
         than the {:.0} GiB budget: lower record_revolutions or steps_per_period, or run fewer \
         crack depths or sweep points",
        total / (1024.0 * 1024.0 * 1024.0),
        cases.len(),
        dm.settings.record_revolutions,
        dm.settings.steps_per_period,
        MEMORY_BUDGET_BYTES / (1024.0 * 1024.0 * 1024.0),
    )))
}
