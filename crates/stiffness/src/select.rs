//! Choosing the one load case a model uses: the only one, or the one at the model's operating
//! torque.

use crate::check::same_torque;
use crate::v2::LoadCase;

/// The load case of `cases` for `torque_n_m`: the only case, else the one stating that torque
/// (to [`crate::check::REL_TOL`]). The error says which torques the entry has.
pub fn load_case<T: LoadCase>(cases: &[T], torque_n_m: Option<f64>) -> Result<&T, String> {
    if let [one] = cases {
        return Ok(one);
    }
    let present: Vec<String> = cases
        .iter()
        .map(|c| match c.torque_n_m() {
            Some(t) => format!("{t} N·m"),
            None => "no torque".into(),
        })
        .collect();
    match torque_n_m {
        Some(t) => cases
            .iter()
            .find(|c| same_torque(c.torque_n_m(), Some(t)))
            .ok_or_else(|| {
                format!(
                    "no load case at the operating torque {t} N·m (the entry has {})",
                    present.join(", ")
                )
            }),
        None => Err(format!(
            "{} load cases ({}) and no operating torque to choose one by",
            cases.len(),
            present.join(", ")
        )),
    }
}
