// The FMI logger callback is C-variadic: a small C shim receives it (src/import/logger.c).
fn main() {
    println!("cargo:rerun-if-changed=src/import/logger.c");
    cc::Build::new().file("src/import/logger.c").warnings(true).compile("cosim_logger");
}
