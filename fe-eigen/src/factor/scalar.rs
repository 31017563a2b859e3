//! The scalar of the numeric factor: f64 for the shift-invert operator, f32 for a Sturm count
//! at half the bytes (its inertia checked a posteriori by [`crate::sturm`]).

use faer::traits::RealField;

mod sealed {
    pub trait Sealed {}
    impl Sealed for f64 {}
    impl Sealed for f32 {}
}

/// The scalar of a numeric factorization: `f64` (the shift-invert operator, and the default
/// everywhere) or `f32` (a Sturm count at half the factor's bytes and 0.6-0.75 of its time on
/// the blade meshes; its inertia is trusted only after the a-posteriori check of
/// [`crate::sturm`]).
///
/// K − σM is always formed in f64 and rounded once per entry to the factor's scalar.
pub trait FactorScalar: RealField + Copy + Send + Sync + sealed::Sealed {
    /// "double" or "single", for reports.
    const NAME: &'static str;
    /// Rounds an f64 to this scalar (round to nearest).
    fn from_f64(x: f64) -> Self;
    /// Widens this scalar to f64 (exact).
    fn to_f64(self) -> f64;
    /// Converts a vector of f64 values, reusing the allocation when this scalar is f64.
    fn from_f64_vec(v: Vec<f64>) -> Vec<Self>;
    /// A spare f64 factor's storage as this scalar's, when this scalar is f64 (else it is
    /// handed back).
    fn from_spare(v: Vec<f64>) -> Result<Vec<Self>, Vec<f64>>;
}

impl FactorScalar for f64 {
    const NAME: &'static str = "double";
    fn from_f64(x: f64) -> Self {
        x
    }
    fn to_f64(self) -> f64 {
        self
    }
    fn from_f64_vec(v: Vec<f64>) -> Vec<Self> {
        v
    }
    fn from_spare(v: Vec<f64>) -> Result<Vec<Self>, Vec<f64>> {
        Ok(v)
    }
}

impl FactorScalar for f32 {
    const NAME: &'static str = "single";
    fn from_f64(x: f64) -> Self {
        x as f32
    }
    fn to_f64(self) -> f64 {
        f64::from(self)
    }
    fn from_f64_vec(v: Vec<f64>) -> Vec<Self> {
        v.into_iter().map(|x| x as f32).collect()
    }
    fn from_spare(v: Vec<f64>) -> Result<Vec<Self>, Vec<f64>> {
        Err(v)
    }
}
