//! The CG's path for drawing: the overlay's (`crate::overlay::trail`), shared with the
//! recorder.

pub use crate::overlay::trail::{ground_point, steady_lap, steady_trail};
