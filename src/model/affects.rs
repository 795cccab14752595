//! What each vehicle value affects: steady states, transient runs, speed limits, and the
//! drawing (the sandbox's view, `render`, recordings), with how, in words. Read by the
//! sandbox's hover texts and checked against `docs/scene.md`'s table (`tests/scenes.rs`),
//! so that an engineer with their own vehicle knows which of the twelve values to measure.

/// What one parameter enters.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[expect(
    clippy::struct_excessive_bools,
    reason = "four independent yes/no columns of a documentation table, not a state"
)]
pub struct Effect {
    /// Dotted registry key (`vehicle.yaw_inertia`).
    pub key: &'static str,
    /// Whether it changes a steady state (`steady`, `ratio-sweep`).
    pub steady: bool,
    /// Whether it changes a transient run (`simulate`) beyond its steady states.
    pub transient: bool,
    /// Whether it changes a speed limit (`limit`).
    pub limits: bool,
    /// Whether it changes the drawing beyond the state drawn: the geometry (hull, tracks,
    /// road wheels) or the scales (the stress bars scale with `W / (2 D L)`).
    pub drawing: bool,
    /// How, in a few words.
    pub how: &'static str,
}

const fn all(key: &'static str, drawing: bool, how: &'static str) -> Effect {
    Effect {
        key,
        steady: true,
        transient: true,
        limits: true,
        drawing,
        how,
    }
}

/// Every vehicle value, in registry order.
pub const VEHICLE: [Effect; 12] = [
    all(
        "vehicle.weight",
        true,
        "the normal stress under the tracks (W / (2 D L)) and so the soil's strength; the mass W / g",
    ),
    all(
        "vehicle.contact_length",
        true,
        "the contact area and the moment arm of the lateral shear (x = X / L)",
    ),
    all(
        "vehicle.track_width",
        true,
        "the contact area, so the normal stress and the soil's strength",
    ),
    all(
        "vehicle.tread",
        true,
        "the lever arm of the tracks' tractions and the load transfer between the tracks",
    ),
    all(
        "vehicle.road_wheel_spacing",
        true,
        "the length of the tension relief at the track ends (none with solver.tension = off)",
    ),
    all(
        "vehicle.cg_height",
        true,
        "the load transfer between the tracks in a turn and on a slope: roll-over",
    ),
    all(
        "vehicle.cg_offset",
        true,
        "the load distribution along the tracks and the pivot offset",
    ),
    Effect {
        key: "vehicle.yaw_inertia",
        steady: false,
        transient: true,
        limits: false,
        drawing: false,
        how: "the yaw equation of motion only: a steady turn has no yaw acceleration",
    },
    all(
        "vehicle.approach_angle",
        true,
        "the front run's tension pressing down (T sin theta_a; none with solver.tension = off)",
    ),
    all(
        "vehicle.departure_angle",
        true,
        "the rear run's tension pressing down (T sin theta_d; none with solver.tension = off)",
    ),
    Effect {
        key: "vehicle.sprocket_power",
        steady: false,
        transient: false,
        limits: true,
        drawing: false,
        how: "the power criterion of the speed limit and the power-over-available flag; no state",
    },
    all(
        "vehicle.rolling_resistance",
        false,
        "a force f_r N_j against each track and the initial shear displacement f_r L (unless set)",
    ),
];

/// What the parameter `key` affects, for the vehicle values.
#[must_use]
pub fn effect(key: &str) -> Option<&'static Effect> {
    VEHICLE.iter().find(|e| e.key == key)
}

impl Effect {
    /// What it enters, in words: "steady states, transients, speed limits, the drawing".
    #[must_use]
    pub fn enters(&self) -> String {
        let parts: Vec<&str> = [
            (self.steady, "steady states"),
            (self.transient, "transients"),
            (self.limits, "speed limits"),
            (self.drawing, "the drawing"),
        ]
        .into_iter()
        .filter_map(|(on, w)| on.then_some(w))
        .collect();
        parts.join(", ")
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::registry::{PARAMS, Section};

    #[test]
    fn every_vehicle_value_says_what_it_affects_in_registry_order() {
        let keys: Vec<&str> = PARAMS
            .iter()
            .filter(|p| p.section() == Some(Section::Vehicle))
            .map(|p| p.key)
            .collect();
        let ours: Vec<&str> = VEHICLE.iter().map(|e| e.key).collect();
        assert_eq!(keys, ours);
        for e in &VEHICLE {
            assert!(!e.enters().is_empty() && !e.how.is_empty(), "{}", e.key);
        }
        assert_eq!(
            effect("vehicle.yaw_inertia").map(Effect::enters).as_deref(),
            Some("transients")
        );
        assert!(effect("soil.a").is_none());
    }
}
