//! Composite Gauss-Legendre quadrature for radial integrals of kernels.

/// Nodes and weights of 8-point Gauss-Legendre on [-1, 1].
const GL8: [(f64, f64); 8] = [
    (-0.960_289_856_497_536_3, 0.101_228_536_290_376_26),
    (-0.796_666_477_413_626_7, 0.222_381_034_453_374_47),
    (-0.525_532_409_916_329, 0.313_706_645_877_887_3),
    (-0.183_434_642_495_649_8, 0.362_683_783_378_362),
    (0.183_434_642_495_649_8, 0.362_683_783_378_362),
    (0.525_532_409_916_329, 0.313_706_645_877_887_3),
    (0.796_666_477_413_626_7, 0.222_381_034_453_374_47),
    (0.960_289_856_497_536_3, 0.101_228_536_290_376_26),
];

/// The integral over R^dim of the radial function g(|x|) supported on |x| <= `radius`:
/// 2 int_0^a g, 2 pi int_0^a g r dr or 4 pi int_0^a g r^2 dr, by 8-point Gauss-Legendre on
/// `panels` equal panels (put panel edges on any kink of g).
pub fn radial_integral(g: impl Fn(f64) -> f64, radius: f64, dim: usize, panels: usize) -> f64 {
    let measure = |r: f64| match dim {
        1 => 2.0,
        2 => 2.0 * std::f64::consts::PI * r,
        _ => 4.0 * std::f64::consts::PI * r * r,
    };
    let width = radius / panels as f64;
    (0..panels)
        .map(|k| {
            let mid = (k as f64 + 0.5) * width;
            GL8.iter()
                .map(|&(x, wt)| {
                    let r = mid + 0.5 * width * x;
                    wt * g(r) * measure(r)
                })
                .sum::<f64>()
                * 0.5
                * width
        })
        .sum()
}
