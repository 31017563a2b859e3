//! Bad beam files: rotorfe beam tables with magnitudes no solver can take and blade files of
//! other tools (docs/blade-files.md), each refused naming the file, line, field and value.
//!
//! Rows as in `common` (exact substrings and exit codes, no tolerance).

mod common;

use common::{Row, check_rows};

/// A uniform beam with EI = 1e300 N m².
const BEAM_EI_1E300: &str = "length_m = 4.61\nroot_offset_m = 0.30\n[uniform]\n\
mass_per_length = 3.5\nei_flap = 1e300\nei_lag = 4.0e5\ngj = 2.0e4\nea = 1.0e8\ne = -0.03\n\
k_m1 = 0.01\nk_m2 = 0.07\n";

/// A uniform beam of 1e-300 kg/m.
const BEAM_MASS_1E_300: &str = "length_m = 4.61\nroot_offset_m = 0.30\n[uniform]\n\
mass_per_length = 1e-300\nei_flap = 2.0e4\nei_lag = 4.0e5\ngj = 2.0e4\nea = 1.0e8\n\
e = -0.03\nk_m1 = 0.01\nk_m2 = 0.07\n";

/// A uniform beam whose flap-torsion coupling exceeds √(EI_flap · GJ) (2e4 N m²).
const BEAM_COUPLING_INDEFINITE: &str = "length_m = 4.61\nroot_offset_m = 0.30\n[uniform]\n\
mass_per_length = 3.5\nei_flap = 2.0e4\nei_lag = 4.0e5\ngj = 2.0e4\nea = 1.0e8\ne = -0.03\n\
k_m1 = 0.01\nk_m2 = 0.07\nk_flap_torsion = 2.5e4\n";

/// An ElastoDyn main input file naming `blade.dat`.
const ED_MAIN: &str = "ElastoDyn main (the lines rotorfe reads)\n  5.0   TipRad   - m\n  0.5   HubRad   - m\n\"blade.dat\"   BldFile(1)   - blade file\n";

/// The same with a 5 kg tip mass.
const ED_MAIN_TIP_MASS: &str = "ElastoDyn main (the lines rotorfe reads)\n  5.0   TipRad   - m\n  5.0   TipMass(1)   - kg\n  0.5   HubRad   - m\n\"blade.dat\"   BldFile(1)   - blade file\n";

/// A three-station ElastoDyn blade file (header on line 15, rows on lines 17-19).
const ED_BLADE: &str = "------- ELASTODYN V1.00.* INDIVIDUAL BLADE INPUT FILE ------\n\
test blade\n\
---------------------- BLADE PARAMETERS ------\n\
          3   NBlInpSt    - Number of blade input stations (-)\n\
          1   BldFlDmp(1) - %\n\
          1   BldFlDmp(2) - %\n\
          1   BldEdDmp(1) - %\n\
---------------------- BLADE ADJUSTMENT FACTORS ------\n\
          1   FlStTunr(1) - -\n\
          1   FlStTunr(2) - -\n\
          1   AdjBlMs     - -\n\
          1   AdjFlSt     - -\n\
          1   AdjEdSt     - -\n\
---------------------- DISTRIBUTED BLADE PROPERTIES ------\n\
BlFract  StrcTwst  BMassDen  FlpStff  EdgStff\n\
(-)      (deg)     (kg/m)    (Nm^2)   (Nm^2)\n\
0.0      8.0       10.0      2.0e4    4.0e5\n\
0.5      4.0       8.0       1.5e4    3.0e5\n\
1.0      0.0       6.0       1.0e4    2.0e5\n";

/// The same with BlFract going back on line 19.
const ED_BLADE_NON_MONOTONE: &str = "------- ELASTODYN V1.00.* INDIVIDUAL BLADE INPUT FILE ------\n\
test blade\n\
---------------------- BLADE PARAMETERS ------\n\
          4   NBlInpSt    - Number of blade input stations (-)\n\
          1   BldFlDmp(1) - %\n\
          1   BldFlDmp(2) - %\n\
          1   BldEdDmp(1) - %\n\
---------------------- BLADE ADJUSTMENT FACTORS ------\n\
          1   FlStTunr(1) - -\n\
          1   FlStTunr(2) - -\n\
          1   AdjBlMs     - -\n\
          1   AdjFlSt     - -\n\
          1   AdjEdSt     - -\n\
---------------------- DISTRIBUTED BLADE PROPERTIES ------\n\
BlFract  StrcTwst  BMassDen  FlpStff  EdgStff\n\
(-)      (deg)     (kg/m)    (Nm^2)   (Nm^2)\n\
0.0      8.0       10.0      2.0e4    4.0e5\n\
0.6      4.0       8.0       1.5e4    3.0e5\n\
0.3      2.0       8.0       1.5e4    3.0e5\n\
1.0      0.0       6.0       1.0e4    2.0e5\n";

/// The three-station blade without its EdgStff column.
const ED_BLADE_NO_EDGSTFF: &str = "------- ELASTODYN V1.00.* INDIVIDUAL BLADE INPUT FILE ------\n\
test blade\n\
---------------------- BLADE PARAMETERS ------\n\
          3   NBlInpSt    - Number of blade input stations (-)\n\
          1   BldFlDmp(1) - %\n\
          1   BldFlDmp(2) - %\n\
          1   BldEdDmp(1) - %\n\
---------------------- BLADE ADJUSTMENT FACTORS ------\n\
          1   FlStTunr(1) - -\n\
          1   FlStTunr(2) - -\n\
          1   AdjBlMs     - -\n\
          1   AdjFlSt     - -\n\
          1   AdjEdSt     - -\n\
---------------------- DISTRIBUTED BLADE PROPERTIES ------\n\
BlFract  StrcTwst  BMassDen  FlpStff\n\
(-)      (deg)     (kg/m)    (Nm^2)\n\
0.0      8.0       10.0      2.0e4\n\
0.5      4.0       8.0       1.5e4\n\
1.0      0.0       6.0       1.0e4\n";

const ROWS: &[Row] = &[
    // Beam magnitudes named by field, not as "statically unstable" or a NaN frequency.
    Row {
        args: &["modes", "--beam", "{dir}/stiff.toml"],
        edit: None,
        files: &[("stiff.toml", BEAM_EI_1E300)],
        code: 1,
        fragments: &["stiff.toml", "ei_flap = 1e300", "1e13"],
    },
    Row {
        args: &["modes", "--beam", "{dir}/light.toml"],
        edit: None,
        files: &[("light.toml", BEAM_MASS_1E_300)],
        code: 1,
        fragments: &["light.toml", "mass_per_length = 1e-300", "kg/m"],
    },
    // A coupled beam whose bending-torsion stiffness is not positive definite.
    Row {
        args: &["modes", "--beam", "{dir}/coupled.toml"],
        edit: None,
        files: &[("coupled.toml", BEAM_COUPLING_INDEFINITE)],
        code: 1,
        fragments: &["k_flap_torsion", "25000"],
    },
    // Blade files of other tools (docs/blade-files.md): each refusal names file, line, field
    // and value.
    Row {
        args: &["modes", "--beam", "{dir}/main.dat"],
        edit: None,
        files: &[("main.dat", ED_MAIN), ("blade.dat", ED_BLADE_NON_MONOTONE)],
        code: 1,
        fragments: &["blade.dat, line 19", "BlFract", "0.3", "strictly ascending"],
    },
    Row {
        args: &["modes", "--beam", "{dir}/main.dat"],
        edit: None,
        files: &[("main.dat", ED_MAIN), ("blade.dat", ED_BLADE_NO_EDGSTFF)],
        code: 1,
        fragments: &["blade.dat, line 15", "`EdgStff` = missing"],
    },
    Row {
        args: &["modes", "--beam", "{dir}/blade.dat"],
        edit: None,
        files: &[("blade.dat", ED_BLADE)],
        code: 1,
        fragments: &["blade.dat, line 4", "NBlInpSt", "ElastoDyn main input file"],
    },
    Row {
        args: &["modes", "--beam", "{dir}/main.dat"],
        edit: None,
        files: &[("main.dat", ED_MAIN_TIP_MASS), ("blade.dat", ED_BLADE)],
        code: 1,
        fragments: &["main.dat, line 3", "TipMass(1)", "= 5", "no point masses"],
    },
    Row {
        args: &[
            "modes",
            "--solver",
            "fe",
            "--write-elastodyn",
            "{dir}/out.dat",
        ],
        edit: None,
        files: &[],
        code: 1,
        fragments: &["--write-elastodyn", "--solver galerkin"],
    },
    // A directory where a file is read: named as the argument it came from, with what was
    // expected, not only the operating system's "Is a directory".
    Row {
        args: &["modes", "--beam", "{dir}"],
        edit: None,
        files: &[],
        code: 1,
        fragments: &["argument --beam", "a directory", "beam properties file"],
    },
    Row {
        args: &["section", "--config", "{dir}"],
        edit: None,
        files: &[],
        code: 1,
        fragments: &["configuration", "a directory", "configuration TOML file"],
    },
    Row {
        args: &["modes", "--write-elastodyn", "{dir}/mine.dat"],
        edit: None,
        files: &[("mine.dat", "mine")],
        code: 1,
        fragments: &["mine.dat exists", "--force"],
    },
];

#[test]
fn every_bad_beam_file_is_refused_naming_file_line_and_field() {
    check_rows(ROWS);
}
