//! How far the fluid has gone through the walls: the check that the wall model holds.

use serde::Serialize;

/// The furthest any fluid particle has gone beyond a wall, a closed tank face or a solid, and
/// which particle, which wall, when and where; while every particle has stayed inside, the
/// closest any came.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Penetration {
    /// How far beyond the wall's face [m] (a box solid's: the face its wall particles hold,
    /// [`crate::case::PlacedSolid::held`]); negative: inside, that far from it.
    pub depth: f64,
    /// The particle's id.
    pub particle: u32,
    /// The tank face ("left", "bottom", ...) or the solid's name.
    pub wall: String,
    /// A box solid's face, named as the tank's ("left" the one facing -x, ...).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub face: Option<String>,
    /// Simulated time [s].
    pub time: f64,
    /// The particle's position [m]; a moving wall's in the frame that moves with it.
    pub position: Vec<f64>,
}
