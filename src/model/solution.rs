//! What one evaluation of the model computed, stage by stage, for display and output.

use super::slip::Centres;

/// One quadrature node of one track: what every stage computed there.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct NodeSample {
    /// Body-frame X of the node from the geometric centre of the contact, m.
    pub x: f64,
    /// Quadrature weight (length of track the node stands for), m.
    pub weight: f64,
    /// Normal stress `R_j` (A5, A6 with the tension relief), Pa; zero where out of contact.
    pub normal_stress: f64,
    /// Normal stress before clamping, Pa: negative where the tension relief or load transfer
    /// has lifted the track off the ground.
    pub normal_stress_raw: f64,
    /// Slip velocity `(w_x, w_y)` of the belt (A37, A34), m/s.
    pub slip: [f64; 2],
    /// Shear displacement `Delta` (A40), m; `None` for a locked track (`V_j = 0`), where it
    /// grows without bound.
    pub displacement: Option<f64>,
    /// Shear strength `tau_M` (A2), Pa.
    pub strength: f64,
    /// Shear stress on the belt, along the regularised slip direction (A7–A9), Pa.
    pub shear: [f64; 2],
    /// The soil that prevails at the node: 0 or 1 the left or right track's own, `2 + k`
    /// the terrain's patch soil `k` ([`super::terrain::Terrain::soil_name`]).
    pub soil: u16,
    /// The share of that soil in the node's constants, `(0.5, 1]` (1 outside a patch
    /// edge's blend band).
    pub soil_share: f32,
}

impl NodeSample {
    /// Whether the node is in contact with the ground.
    #[must_use]
    pub fn in_contact(&self) -> bool {
        self.normal_stress > 0.0
    }
    /// Magnitude of the shear stress, Pa.
    #[must_use]
    pub fn shear_magnitude(&self) -> f64 {
        self.shear[0].hypot(self.shear[1])
    }
    /// Magnitude of the slip velocity, m/s.
    #[must_use]
    pub fn slip_speed(&self) -> f64 {
        self.slip[0].hypot(self.slip[1])
    }
}

/// One track's share of a solution.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct TrackSolution {
    /// Track speed `V_j` (belt relative to hull, rearward positive), m/s.
    pub speed: f64,
    /// Longitudinal slip velocity `w_x,j` (A37), m/s.
    pub slip_long: f64,
    /// Track tension / traction `T_j = D ∫ tau_x dX` (A10), N.
    pub tension: f64,
    /// Lateral soil force `D ∫ tau_y dX`, N.
    pub lateral_force: f64,
    /// Yaw moment of this track's shear stress about the CG, N m.
    pub moment: f64,
    /// Normal load `N_j` (A5 integrated), N.
    pub normal_load: f64,
    /// Rolling resistance `f_r N_j sgn(V_j)` (A46), N (opposes the belt's motion).
    pub rolling_resistance: f64,
    /// Least normal stress along the track before clamping, Pa (negative: lift-off).
    pub min_normal_stress: f64,
    /// Least normal stress from load transfer and slope alone (A5 without the tension
    /// relief), Pa: negative where load transfer lifts the track off (roll-over onset).
    pub min_base_stress: f64,
    /// Slip dissipation `D ∫ (tau_x w_x + tau_y w_y) dX`, W.
    pub dissipation: f64,
    /// Power `P_j` = slip dissipation + `f_r N_j |V_j|` (A59), W.
    pub power: f64,
    /// Sprocket power `T_j V_j`, W.
    pub sprocket_power: f64,
    /// The quadrature nodes, rear to front.
    pub nodes: Vec<NodeSample>,
}

/// Everything one evaluation of the model computed.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Solution {
    /// Time, s (transient) or 0 (steady).
    pub time: f64,
    /// Body-frame CG velocity `(v_x, v_y)`, m/s.
    pub velocity: [f64; 2],
    /// Yaw rate `r`, rad/s (counter-clockwise positive).
    pub yaw_rate: f64,
    /// World pose `(x, y, psi)` of the CG, m, m, rad.
    pub pose: [f64; 3],
    /// Body-frame CG acceleration `(a_x, a_y)` (A44), m/s^2.
    pub acceleration: [f64; 2],
    /// Yaw acceleration `dr/dt`, rad/s^2.
    pub yaw_accel: f64,
    /// Along-slope gravity per unit weight in the body frame `(g_x, g_y)` (A54, A55).
    pub slope_gravity: [f64; 2],
    /// The tracks, `[left, right]`.
    pub tracks: [TrackSolution; 2],
    /// Centres of rotation and pivot offset; `None` in straight running.
    pub centres: Option<Centres>,
    /// Why this state is not an ordinary turn (power over the available, pivot beyond the
    /// contact, lift-off, CG faster than the tracks, off the branch); empty when none
    /// ([`super::validity`]).
    pub warnings: Vec<super::Warning>,
    /// Where the hull stood on the model's terrain (the local plane of a height grid, the
    /// soil under each track); `None` without a terrain or in a steady state.
    pub contact: Option<super::terrain::Contact>,
}

impl Solution {
    /// Speed of the CG, m/s.
    #[must_use]
    pub fn speed(&self) -> f64 {
        self.velocity[0].hypot(self.velocity[1])
    }

    /// Side-slip angle `alpha = atan2(v_y, v_x)`, rad (zero at rest).
    #[must_use]
    pub fn side_slip(&self) -> f64 {
        if self.speed() > 0.0 {
            self.velocity[1].atan2(self.velocity[0])
        } else {
            0.0
        }
    }

    /// Lateral acceleration of the CG in g, body frame (positive to the left).
    #[must_use]
    pub fn lateral_accel_g(&self, gravity: f64) -> f64 {
        self.acceleration[1] / gravity
    }

    /// Radius of curvature of the CG path (A29), m: `v^3 / |v_x a_y - v_y a_x|`; in steady
    /// state this is `v / |r|`. `None` when the path is straight (or the vehicle at rest).
    #[must_use]
    pub fn radius(&self) -> Option<f64> {
        let [vx, vy] = self.velocity;
        let [ax, ay] = self.acceleration;
        let v = self.speed();
        let cross = (vx * ay - vy * ax).abs();
        if v <= 1e-9 {
            // Turning on the spot: the CG does not move; report the distance to the ICR.
            return self.centres.map(|c| c.pivot_offset.hypot(c.hull[1]));
        }
        let rad = v * v * v / cross;
        (cross > 0.0 && rad.is_finite() && rad < 1e9).then_some(rad)
    }

    /// Index of the outer track: the left one in a right turn (`r < 0`); in straight running
    /// the faster track (left on a tie).
    #[must_use]
    pub fn outer(&self) -> usize {
        outer_track(self.yaw_rate, [self.tracks[0].speed, self.tracks[1].speed])
    }

    /// Steering ratio `epsilon = V_outer / V_inner`; `None` when the inner track is locked.
    #[must_use]
    pub fn steering_ratio(&self) -> Option<f64> {
        let o = self.outer();
        let vi = self.tracks[1 - o].speed;
        (vi.abs() > 1e-12).then(|| self.tracks[o].speed / vi)
    }

    /// `PT`, the total power of (A61), W.
    #[must_use]
    pub fn power_total(&self) -> f64 {
        self.tracks[0].power + self.tracks[1].power
    }

    /// `PTD = P_outer - P_inner` (A61), W.
    #[must_use]
    pub fn power_diff(&self) -> f64 {
        let o = self.outer();
        self.tracks[o].power - self.tracks[1 - o].power
    }

    /// Total sprocket power `Σ T_j V_j`, W.
    #[must_use]
    pub fn sprocket_power_total(&self) -> f64 {
        self.tracks[0].sprocket_power + self.tracks[1].sprocket_power
    }

    /// Total slip dissipation, W.
    #[must_use]
    pub fn dissipation(&self) -> f64 {
        self.tracks[0].dissipation + self.tracks[1].dissipation
    }

    /// `xi_j = C_j / L` of `[left, right]`; `None` in straight running.
    #[must_use]
    pub fn xi(&self, contact_length: f64) -> Option<[f64; 2]> {
        self.centres
            .map(|c| c.icr_offset.map(|o| o / contact_length))
    }
}

/// The outer track of a motion: left when `r < 0`, right when `r > 0`; in straight running
/// the faster track, left on a tie (for display: the paper's tension rule treats a tie as
/// both tracks outer, docs/model.md section 4, see `forces::evaluate`).
#[must_use]
pub fn outer_track(r: f64, speeds: [f64; 2]) -> usize {
    if r < -super::slip::STRAIGHT_YAW_RATE {
        super::Side::Left.index()
    } else if r > super::slip::STRAIGHT_YAW_RATE || speeds[1] > speeds[0] {
        super::Side::Right.index()
    } else {
        super::Side::Left.index()
    }
}
