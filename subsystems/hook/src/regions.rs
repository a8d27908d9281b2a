//! Where along the hook a stress peak is: the named regions of the head
//! geometry and the fixed stations both levels report the stress at.
//!
//! For hook-rigid a region is the stretch of the hook up to the far end of
//! its capsule of the head chain along the head frame's x axis (distance
//! from the hook point towards the pivot), after the previous capsules'
//! stretches; past the last capsule the hook is shank. hook-fe's regions
//! are its mesh's (`head_length`, ... in [`crate::fe::params`]). The codes
//! written to the `*_region` outputs are 1-based indices into
//! [`HEAD_REGIONS`] (0: no stress yet).

use crate::head::HEAD_REGIONS;
use tailhook_interfaces::contact_geometry::HeadGeometry;

/// Stations along the hook with a `von_mises_along[k]` output.
pub const STRESS_STATIONS: usize = 16;

/// Station k (0-based) as a fraction of the pivot-to-hook-point length:
/// the midpoints of 16 equal stretches, so the pivot and the free hook point
/// (zero moment) are not sampled.
pub fn station_fraction(k: usize) -> f64 {
    (k as f64 + 0.5) / STRESS_STATIONS as f64
}

/// The region (0-based index into [`HEAD_REGIONS`]) at `from_tip` metres
/// from the hook point along the hook.
pub fn region_at(head: &HeadGeometry, from_tip: f64) -> usize {
    let shank = HEAD_REGIONS.len() - 1;
    let mut end = f64::NEG_INFINITY;
    head.capsules
        .iter()
        .position(|c| {
            end = end.max(c.a[0].max(c.b[0]));
            from_tip <= end
        })
        .unwrap_or(shank)
}

/// The output code of region index `i`: i + 1.
pub fn region_code(i: usize) -> f64 {
    (i + 1) as f64
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_head_regions_in_order_from_the_hook_point() {
        let g = crate::head::default_head();
        let names: Vec<&str> =
            [0.01, 0.025, 0.1, 0.2, 0.5, 1.4].iter().map(|d| HEAD_REGIONS[region_at(&g, *d)]).collect();
        assert_eq!(names, ["head", "groove", "groove", "head-shank junction", "shank", "shank"]);
    }
}
