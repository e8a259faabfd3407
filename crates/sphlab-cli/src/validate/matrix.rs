//! The runs of a validation (CASES.md): per case the kernels it names, each a variant of the
//! seed case file made by `--set` overrides, at the reported or (`--quick`) the coarse test
//! resolution.

use std::fmt;

/// A validation case.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum CaseName {
    /// Still water, pressure at A (CASES.md section 1).
    Hydrostatic,
    /// Impact pressure on the far wall against Lobovsky et al. 2014 (section 2).
    DamBreakPressure,
    /// Surge front and column height against Martin & Moyce 1952 (section 3).
    DamBreakFront,
    /// The kernel table and figure (section 4); no simulation.
    Kernels,
}

impl CaseName {
    /// Every case, in report order.
    pub const ALL: [CaseName; 4] = [
        CaseName::Hydrostatic,
        CaseName::DamBreakPressure,
        CaseName::DamBreakFront,
        CaseName::Kernels,
    ];

    /// The name on the command line, in metrics.json and of the seed case file.
    pub fn name(self) -> &'static str {
        match self {
            CaseName::Hydrostatic => "hydrostatic",
            CaseName::DamBreakPressure => "dam_break_pressure",
            CaseName::DamBreakFront => "dam_break_front",
            CaseName::Kernels => "kernels",
        }
    }

    /// The case named `name`.
    pub fn parse(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|c| c.name() == name)
    }
}

impl fmt::Display for CaseName {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// A kernel choice of the matrix.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum KernelChoice {
    /// A kernel by its case-file name, without parameter.
    Named(&'static str),
    /// The rational kernel at kappa, with the paper's constant or the exact one.
    Rational {
        /// Sharpness.
        kappa: f64,
        /// `normalisation = "paper"`.
        paper: bool,
    },
}

impl KernelChoice {
    fn sets(self) -> Vec<String> {
        match self {
            KernelChoice::Named(name) => vec![format!("kernel.name={name}")],
            KernelChoice::Rational { kappa, paper } => {
                let mut sets = vec![
                    "kernel.name=rational".into(),
                    format!("kernel.kappa={kappa}"),
                ];
                if paper {
                    sets.push("kernel.normalisation=paper".into());
                }
                sets
            }
        }
    }

    fn slug(self) -> String {
        match self {
            KernelChoice::Named(name) => name.to_string(),
            KernelChoice::Rational { kappa, paper } => {
                format!("rational_k{kappa}{}", if paper { "_paper" } else { "" })
            }
        }
    }

    fn label(self) -> String {
        match self {
            KernelChoice::Named(name) => name.to_string(),
            KernelChoice::Rational { kappa, paper } => {
                format!(
                    "rational(kappa={kappa}{})",
                    if paper { ", paper" } else { "" }
                )
            }
        }
    }

    /// One of the standard kernels (not rational).
    pub fn is_standard(self) -> bool {
        matches!(self, KernelChoice::Named(_))
    }
}

/// One run of the matrix.
#[derive(Clone, Debug, PartialEq)]
pub struct Variant {
    /// Its case.
    pub case: CaseName,
    /// The kernel.
    pub kernel: KernelChoice,
    /// Kernel gradient correction on.
    pub corrected: bool,
    /// Folder and metrics.json key, e.g. `rational_k4_kgc`.
    pub slug: String,
    /// Table and legend text, e.g. `rational(kappa=4) + KGC`.
    pub label: String,
    /// The overrides that make it from the seed case file.
    pub sets: Vec<String>,
}

const STANDARD: [&str; 5] = [
    "gaussian",
    "cubic_spline",
    "quintic_spline",
    "wendland_c2",
    "wendland_c4",
];

fn rational(kappa: f64) -> KernelChoice {
    KernelChoice::Rational {
        kappa,
        paper: false,
    }
}

/// The kernels of each simulated case, as CASES.md lists them.
fn kernels(case: CaseName) -> Vec<KernelChoice> {
    let standard = STANDARD.iter().map(|&n| KernelChoice::Named(n));
    match case {
        CaseName::Hydrostatic => {
            let mut k: Vec<KernelChoice> = [4.0, 5.0, 6.0].map(rational).to_vec();
            k.extend([4.0, 5.0, 6.0].map(|kappa| KernelChoice::Rational { kappa, paper: true }));
            k.extend(standard);
            k
        }
        CaseName::DamBreakPressure => vec![
            KernelChoice::Named("gaussian"),
            rational(10.0),
            KernelChoice::Named("wendland_c2"),
        ],
        CaseName::DamBreakFront => {
            let mut k = vec![rational(4.0)];
            k.extend(standard);
            k
        }
        CaseName::Kernels => Vec::new(),
    }
}

/// The overrides of `--quick`: the coarse test resolutions, over each case's own time (the
/// still tank's p_A is judged over 2-3 s, as CASES.md has it, after the rational kernels'
/// start-up burst has died down).
fn quick_sets(case: CaseName) -> Vec<String> {
    let sets: &[&str] = match case {
        CaseName::Hydrostatic => &["resolution.dp=0.02"],
        CaseName::DamBreakPressure => &["resolution.dp=0.01"],
        CaseName::DamBreakFront => &["resolution.dp=0.0028575"],
        CaseName::Kernels => &[],
    };
    sets.iter().map(|s| s.to_string()).collect()
}

/// Every run of `case`; the hydrostatic case has each kernel with and without correction.
pub fn variants(case: CaseName, quick: bool) -> Vec<Variant> {
    let corrections: &[bool] = match case {
        CaseName::Hydrostatic => &[false, true],
        _ => &[false],
    };
    let mut out = Vec::new();
    for kernel in kernels(case) {
        for &corrected in corrections {
            let mut sets = kernel.sets();
            sets.push(format!("kernel.gradient_correction={corrected}"));
            sets.extend(["output.vtk=false".into(), "output.animation=false".into()]);
            if quick {
                sets.extend(quick_sets(case));
            }
            out.push(Variant {
                case,
                kernel,
                corrected,
                slug: format!("{}{}", kernel.slug(), if corrected { "_kgc" } else { "" }),
                label: format!(
                    "{}{}",
                    kernel.label(),
                    if corrected { " + KGC" } else { "" }
                ),
                sets,
            });
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_matrix_is_the_one_cases_md_lists() {
        let h = variants(CaseName::Hydrostatic, false);
        assert_eq!(
            h.len(),
            2 * (3 + 3 + 5),
            "every kernel with and without correction"
        );
        assert!(h.iter().any(|v| v.slug == "rational_k5_paper_kgc"));
        assert!(h.iter().any(|v| v.slug == "gaussian"));
        let p: Vec<String> = variants(CaseName::DamBreakPressure, false)
            .into_iter()
            .map(|v| v.slug)
            .collect();
        assert_eq!(p, ["gaussian", "rational_k10", "wendland_c2"]);
        let f = variants(CaseName::DamBreakFront, true);
        assert_eq!(f.len(), 6);
        assert!(f[0].sets.contains(&"resolution.dp=0.0028575".to_string()));
        assert!(variants(CaseName::Kernels, false).is_empty());
    }
}
