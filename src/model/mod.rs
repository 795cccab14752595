//! The physics core: the WES terrain–vehicle interaction model for steering (GL-82-4,
//! Appendix A), restated in one signed frame (`docs/model.md`).
//!
//! # The frame, written down once
//!
//! Body frame: x forward, y left, z up; origin at the geometric centre of the track–ground
//! contact; the CG on the x axis at `C_X` (forward positive), at height `H`. Yaw rate `r`
//! counter-clockwise positive (a left turn); `psi` the yaw angle in the world frame. Track
//! `j` in `{left, right}` lies at `y_j = s_j B/2`, `s_left = +1`, `s_right = -1`. A track
//! speed `V_j` is the speed of the belt relative to the hull, positive when the ground run
//! moves rearward (driving the vehicle forward). "Outer" and "inner" (the paper's tracks 1
//! and 2) are derived from the sign of `r`. The paper's yaw rate is `omega = -r`.
//!
//! # Layout
//!
//! [`Model`] holds validated parameters and never changes during a run; a [`State`] holds
//! what does; the stages ([`soil`], [`normal`], [`tension`], [`slip`], [`shear`],
//! [`forces`], [`power`]) are plain functions named after the report's equations; a
//! [`Solution`] holds what each stage computed, for the renderer, the recorder and the CLI.

pub mod affects;
pub mod branch;
pub mod continuation;
pub mod dimension;
pub mod drive;
pub mod forces;
mod kernel;
pub mod limits;
pub mod mohr_coulomb;
pub mod newton;
pub mod normal;
pub mod params;
pub mod power;
pub mod quad;
pub mod rapid;
pub mod real;
pub mod registry;
pub mod shear;
pub mod slip;
pub mod soil;
mod solution;
pub mod steady;
pub mod tension;
pub mod terrain;
pub mod transient;
pub mod validity;

pub use dimension::Dimension;
pub use params::{Ground, Options, ParamError, Soil, TensionRule, Vehicle};
pub use real::{Dual, Real};
pub use registry::Parameters;
pub use solution::{NodeSample, Solution, TrackSolution};
pub use validity::Warning;

/// One of the two tracks: its index into `[left, right]` arrays, its lateral sign `s_j`
/// and its name.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Side {
    /// The left track (`y = +B/2`).
    Left,
    /// The right track (`y = -B/2`).
    Right,
}

impl Side {
    /// Both tracks, in array order.
    pub const BOTH: [Self; 2] = [Self::Left, Self::Right];

    /// Index into `[left, right]` arrays: 0 left, 1 right.
    #[must_use]
    pub const fn index(self) -> usize {
        match self {
            Self::Left => 0,
            Self::Right => 1,
        }
    }

    /// The track at index `j` of a `[left, right]` array (0 left, any other right).
    #[must_use]
    pub const fn of(j: usize) -> Self {
        if j == 0 { Self::Left } else { Self::Right }
    }

    /// Lateral sign `s_j`: +1 left, -1 right (the track lies at `y = s_j B/2`).
    #[must_use]
    pub const fn sign(self) -> f64 {
        match self {
            Self::Left => 1.0,
            Self::Right => -1.0,
        }
    }

    /// The name used in scenes, output and recordings (`left`, `right`).
    #[must_use]
    pub const fn name(self) -> &'static str {
        match self {
            Self::Left => "left",
            Self::Right => "right",
        }
    }

    /// The other track.
    #[must_use]
    pub const fn other(self) -> Self {
        match self {
            Self::Left => Self::Right,
            Self::Right => Self::Left,
        }
    }
}

impl std::fmt::Display for Side {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

impl<T> std::ops::Index<Side> for [T; 2] {
    type Output = T;
    fn index(&self, side: Side) -> &T {
        &self[side.index()]
    }
}

impl<T> std::ops::IndexMut<Side> for [T; 2] {
    fn index_mut(&mut self, side: Side) -> &mut T {
        &mut self[side.index()]
    }
}

/// Turn direction of a steady turn.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Turn {
    /// Counter-clockwise seen from above (`r > 0`); the right track is outer.
    Left,
    /// Clockwise seen from above (`r < 0`); the left track is outer.
    Right,
}

impl Turn {
    /// Sign of the yaw rate: +1 left, -1 right.
    #[must_use]
    pub fn sign(self) -> f64 {
        match self {
            Self::Left => 1.0,
            Self::Right => -1.0,
        }
    }
    /// Index of the outer track.
    #[must_use]
    pub fn outer(self) -> usize {
        self.outer_side().index()
    }

    /// The outer track.
    #[must_use]
    pub fn outer_side(self) -> Side {
        match self {
            Self::Left => Side::Right,
            Self::Right => Side::Left,
        }
    }
    /// The spelling used on the command line and in scenes.
    #[must_use]
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Left => "left",
            Self::Right => "right",
        }
    }
}

/// The immutable model: validated parameters and the constants derived from them.
#[derive(Clone, Debug)]
pub struct Model {
    /// The vehicle.
    pub vehicle: Vehicle,
    /// The soil.
    pub soil: Soil,
    /// The ground.
    pub ground: Ground,
    /// Solver options.
    pub options: Options,
    /// Mass `m = W / g`, kg.
    pub mass: f64,
    /// Effective shear stiffness `G_e` (with the shear-box correction if enabled), Pa/m.
    pub g_e: f64,
    /// A different soil under each track (left, right), or `None`: [`Model::soil`] under
    /// both (a steady state's split soil; docs/model.md section 13).
    pub track_soils: Option<[Soil; 2]>,
    /// The soil under each track: `track_soils`, or [`Model::soil`] twice.
    pub(crate) soil_of: [Soil; 2],
    /// `G_e` of each track's soil, Pa/m.
    pub(crate) g_e_of: [f64; 2],
    /// Ground that varies (soil patches, a height grid), or `None`: [`Model::ground`] and
    /// the soils above everywhere (docs/model.md section 14; [`Model::with_terrain`]).
    pub terrain: Option<std::sync::Arc<terrain::Terrain>>,
    /// The constants (with `G_e`) of the terrain's patch soils.
    pub(crate) patch_mix: Vec<terrain::Mix>,
    /// Initial shear displacement `Delta_I`, m.
    pub delta_i: f64,
    /// Gauss–Legendre nodes on `[-1, 1]`.
    pub(crate) gl_x: Vec<f64>,
    /// Gauss–Legendre weights.
    pub(crate) gl_w: Vec<f64>,
    /// A coarser Gauss–Legendre rule (nodes, weights) on `[-1, 1]` for Newton Jacobians
    /// ([`forces::Rule::Jacobian`]): a Jacobian need only be close for Newton to converge,
    /// the residual it drives to zero is the fine rule's.
    pub(crate) gl_coarse: (Vec<f64>, Vec<f64>),
}

impl Model {
    /// Validates the parameters and derives the model constants.
    ///
    /// # Errors
    /// The first parameter out of its valid range.
    pub fn new(
        vehicle: Vehicle,
        soil: Soil,
        ground: Ground,
        options: Options,
    ) -> Result<Self, ParamError> {
        let p = Parameters {
            vehicle,
            soil,
            ground,
            options,
            track_soils: None,
            terrain: None,
        };
        p.validate()?;
        let Parameters {
            vehicle,
            soil,
            ground,
            options,
            ..
        } = p;
        let mass = vehicle.weight / options.gravity;
        let g_e = if options.shear_box_correction {
            soil.g * params::SHEAR_BOX_LENGTH / vehicle.contact_length
        } else {
            soil.g
        };
        let delta_i = options
            .initial_displacement
            .unwrap_or(vehicle.rolling_resistance * vehicle.contact_length);
        let (gl_x, gl_w) = quad::gauss_legendre(options.nodes_per_panel);
        let gl_coarse = quad::gauss_legendre(options.nodes_per_panel.div_ceil(3).max(2));
        Ok(Self {
            soil_of: [soil.clone(), soil.clone()],
            g_e_of: [g_e, g_e],
            track_soils: None,
            terrain: None,
            patch_mix: Vec::new(),
            vehicle,
            soil,
            ground,
            options,
            mass,
            g_e,
            delta_i,
            gl_x,
            gl_w,
            gl_coarse,
        })
    }

    /// A model from a parameter snapshot (validated), as [`Model::new`].
    ///
    /// # Errors
    /// The first parameter out of its valid range.
    pub fn from_parameters(p: Parameters) -> Result<Self, ParamError> {
        Self::new(p.vehicle, p.soil, p.ground, p.options)?
            .with_track_soils(p.track_soils)?
            .with_terrain(p.terrain)
    }

    /// The model's parameters (a copy), for reading or changing by registry key.
    #[must_use]
    pub fn parameters(&self) -> Parameters {
        Parameters {
            vehicle: self.vehicle.clone(),
            soil: self.soil.clone(),
            ground: self.ground.clone(),
            options: self.options.clone(),
            track_soils: self.track_soils.clone(),
            terrain: self.terrain.clone(),
        }
    }

    /// The same model with a soil of its own under each track (`[left, right]`), or with
    /// [`Model::soil`] under both (`None`); validated like [`Model::soil`]. A steady state's
    /// split soil: one track in mud, the other on firm ground (docs/model.md section 13).
    ///
    /// # Errors
    /// A constant of either soil out of range, named `ground.soil_left` or
    /// `ground.soil_right`.
    pub fn with_track_soils(mut self, soils: Option<[Soil; 2]>) -> Result<Self, ParamError> {
        let Some(soils_of) = soils.clone() else {
            // `Model::soil` under both: validated and its `G_e` derived by `Model::new`.
            self.soil_of = [self.soil.clone(), self.soil.clone()];
            self.g_e_of = [self.g_e, self.g_e];
            self.track_soils = None;
            return Ok(self);
        };
        for (soil, field) in soils_of
            .iter()
            .zip(["ground.soil_left", "ground.soil_right"])
        {
            soil.validate().map_err(|e| ParamError {
                field,
                requirement: format!("{}: {}", e.field, e.requirement),
                requirement_us: format!("{}: {}", e.field, e.requirement_us),
                ..e
            })?;
        }
        let g_e = |s: &Soil| {
            if self.options.shear_box_correction {
                s.g * params::SHEAR_BOX_LENGTH / self.vehicle.contact_length
            } else {
                s.g
            }
        };
        self.g_e_of = [g_e(&soils_of[0]), g_e(&soils_of[1])];
        self.soil_of = soils_of;
        self.track_soils = soils;
        Ok(self)
    }

    /// The same model on a terrain (soil patches, a height grid), or on [`Model::ground`]
    /// with no patches (`None`); validated (docs/model.md section 14).
    ///
    /// # Errors
    /// A patch, patch soil or height grid that cannot be used
    /// ([`terrain::Terrain::validate`]).
    pub fn with_terrain(
        mut self,
        terrain: Option<std::sync::Arc<terrain::Terrain>>,
    ) -> Result<Self, ParamError> {
        self.patch_mix = Vec::new();
        if let Some(t) = &terrain {
            t.validate()?;
            self.patch_mix = t
                .soils
                .iter()
                .map(|s| {
                    let g_e = if self.options.shear_box_correction {
                        s.soil.g * params::SHEAR_BOX_LENGTH / self.vehicle.contact_length
                    } else {
                        s.soil.g
                    };
                    terrain::Mix::of(&s.soil, g_e)
                })
                .collect();
        }
        self.terrain = terrain;
        Ok(self)
    }

    /// The terrain and its patch soils' constants, for the node lookups.
    pub(crate) fn patches(&self) -> Option<(&terrain::Terrain, &[terrain::Mix])> {
        Some((self.terrain.as_deref()?, &self.patch_mix))
    }

    /// The height grid of the terrain, if any.
    #[must_use]
    pub fn heights(&self) -> Option<&terrain::HeightGrid> {
        self.terrain.as_ref()?.heights.as_ref()
    }

    /// The soil under track `side`.
    #[must_use]
    pub fn soil_under(&self, side: Side) -> &Soil {
        &self.soil_of[side.index()]
    }

    /// Whether the two tracks run on different soils.
    #[must_use]
    pub fn split_soil(&self) -> bool {
        self.soil_of[0] != self.soil_of[1]
    }

    /// The same model with other options (validated).
    ///
    /// # Errors
    /// An option out of range.
    pub fn with_options(&self, options: Options) -> Result<Self, ParamError> {
        Self::new(
            self.vehicle.clone(),
            self.soil.clone(),
            self.ground.clone(),
            options,
        )?
        .with_track_soils(self.track_soils.clone())?
        .with_terrain(self.terrain.clone())
    }

    /// The same model on another soil (validated).
    ///
    /// # Errors
    /// A soil constant out of range.
    pub fn with_soil(&self, soil: Soil) -> Result<Self, ParamError> {
        Self::new(
            self.vehicle.clone(),
            soil,
            self.ground.clone(),
            self.options.clone(),
        )?
        .with_track_soils(self.track_soils.clone())?
        .with_terrain(self.terrain.clone())
    }

    /// The same model with another vehicle (validated).
    ///
    /// # Errors
    /// A vehicle parameter out of range.
    pub fn with_vehicle(&self, vehicle: Vehicle) -> Result<Self, ParamError> {
        Self::new(
            vehicle,
            self.soil.clone(),
            self.ground.clone(),
            self.options.clone(),
        )?
        .with_track_soils(self.track_soils.clone())?
        .with_terrain(self.terrain.clone())
    }

    /// The same model on other ground (validated).
    ///
    /// # Errors
    /// The slope out of range.
    pub fn with_ground(&self, ground: Ground) -> Result<Self, ParamError> {
        Self::new(
            self.vehicle.clone(),
            self.soil.clone(),
            ground,
            self.options.clone(),
        )?
        .with_track_soils(self.track_soils.clone())?
        .with_terrain(self.terrain.clone())
    }
}

/// The motion of the vehicle at one instant: what the transient integrates and the steady
/// solvers solve for.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct State {
    /// Time, s.
    pub time: f64,
    /// World x of the CG, m.
    pub x: f64,
    /// World y of the CG, m.
    pub y: f64,
    /// Yaw angle `psi`, counter-clockwise from world x, rad.
    pub psi: f64,
    /// Body-frame CG velocity, forward, m/s.
    pub v_x: f64,
    /// Body-frame CG velocity, to the left, m/s.
    pub v_y: f64,
    /// Yaw rate `r`, counter-clockwise positive, rad/s.
    pub r: f64,
    /// Track tensions `T_j = D ∫ tau_x dX` of the last solution, `[left, right]`, N.
    /// Carried so that a solve can start from them.
    pub tension: [f64; 2],
}

impl State {
    /// The motion of a steady state `sol` (its velocity, yaw rate and tensions) at time
    /// `time`, at the world origin heading along world x (`psi = 0`, the heading the steady
    /// solvers use for the ground's aspect): where a run from that steady state starts.
    #[must_use]
    pub fn of_steady(sol: &Solution, time: f64) -> Self {
        Self {
            time,
            v_x: sol.velocity[0],
            v_y: sol.velocity[1],
            r: sol.yaw_rate,
            tension: [sol.tracks[0].tension, sol.tracks[1].tension],
            ..Self::default()
        }
    }

    /// A state moving straight ahead at `speed` (m/s), at the world origin, heading along world x.
    #[must_use]
    pub fn straight(speed: f64) -> Self {
        Self {
            v_x: speed,
            ..Self::default()
        }
    }
}
