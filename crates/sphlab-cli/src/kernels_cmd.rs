//! `sphlab kernels`: the kernel table and, with `--plot`, the seed's fig. 3.

use std::path::Path;

/// Prints the table; writes the figure when asked.
pub fn kernels(dim: usize, h_over_dp: f64, plot: Option<&Path>) -> anyhow::Result<()> {
    print!("{}", sphlab_viz::kernels::table(dim, h_over_dp));
    if let Some(path) = plot {
        for file in sphlab_viz::kernels::write_figure(path)? {
            println!("wrote {}", file.display());
        }
    }
    Ok(())
}
