//! The call-sequence fuzzer (`tests/fuzz/main.rs`) for a bounded time in every test run: every
//! built FMU gets random call sequences with hostile arguments and corrupted states, each batch
//! in a child process with a memory limit; a crash, a hang or a forbidden fmi2OK fails the test
//! with the seed to replay. `FUZZ_SECONDS` sets the budget (default 60 s over every FMU of the
//! catalog).

#[test]
fn random_call_sequences_never_crash_hang_or_get_a_forbidden_ok() {
    let seconds = std::env::var("FUZZ_SECONDS").unwrap_or_else(|_| "60".into());
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_fmi2-fuzz")).args(["run", "--seconds", &seconds, "--seed", "20261215"]).output().unwrap();
    let text = String::from_utf8_lossy(&out.stdout);
    println!("{text}");
    assert!(out.status.success(), "the fuzzer found a failure:\n{text}{}", String::from_utf8_lossy(&out.stderr));
    let total: u64 = text.lines().find_map(|l| l.strip_prefix("total ")).and_then(|l| l.split_whitespace().next()).and_then(|n| n.parse().ok()).unwrap_or(0);
    assert!(total >= 1000, "only {total} sequences ran:\n{text}");
}
