//! The crates' roles as the layout states them: the Python package and the `quadsim` library
//! load the FMUs as files and link no model crate (only the CLI packs them, through `bundle`).

use std::process::Command;

/// The normal (non-dev, non-build) dependencies of `package`, by crate name.
fn dependencies(package: &str, features: &[&str]) -> Vec<String> {
    let cargo = option_env!("CARGO").unwrap_or("cargo");
    let out = Command::new(cargo)
        .args(["tree", "--offline", "-e", "normal", "--prefix", "none", "-p", package])
        .args(features)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("cargo tree runs");
    assert!(out.status.success(), "cargo tree -p {package}: {}", String::from_utf8_lossy(&out.stderr));
    String::from_utf8_lossy(&out.stdout).lines().filter_map(|l| l.split_whitespace().next()).map(str::to_string).collect()
}

const MODEL_CRATES: [&str; 8] = ["bundle", "fmi2-export", "fmu-plant", "fmu-controllers", "wind", "signal", "sensing", "clarabel"];

#[test]
fn the_python_package_and_the_study_library_link_no_model_crate() {
    for (package, features) in [("quadsim-python", &[][..]), ("quadsim", &["--no-default-features"][..])] {
        let deps = dependencies(package, features);
        assert!(deps.iter().any(|d| d == "cosim"), "{package} links cosim: {deps:?}");
        let models: Vec<&str> = MODEL_CRATES.iter().copied().filter(|m| deps.iter().any(|d| d == m)).collect();
        assert!(models.is_empty(), "{package} links the model crates {models:?}");
    }
    // the command line packs the FMUs: it links them
    assert!(dependencies("quadsim", &[]).iter().any(|d| d == "bundle"));
}
