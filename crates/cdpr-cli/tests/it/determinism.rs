//! Same seed, same result on any thread count: `plan`, `run` and `workspace` print the
//! same numbers, bit for bit, on 1, 2 and 8 threads (`RAYON_NUM_THREADS`) — only the
//! timings (`elapsed_ms`, `poses_per_second`) may differ. Numbers are compared as the f64s
//! serde_json reads back from the shortest round-trip text it writes, so equal values are
//! equal bits.

use crate::common::*;

use serde_json::Value;
use std::process::Command;

/// The keys that measure time, and so differ between any two runs.
const TIMINGS: [&str; 2] = ["elapsed_ms", "poses_per_second"];

/// `cdpr --json ARGS` on `threads` threads: the exit status and the JSON without timings.
fn on_threads(args: &[&str], threads: usize) -> (Option<i32>, Value) {
    let out = Command::new(env!("CARGO_BIN_EXE_cdpr"))
        .arg("--json")
        .args(args)
        .env("RAYON_NUM_THREADS", threads.to_string())
        .output()
        .unwrap();
    let mut v = json(&out);
    if let Some(o) = v.as_object_mut() {
        for key in TIMINGS {
            o.remove(key);
        }
    }
    (out.status.code(), v)
}

fn assert_same_on_1_2_8_threads(args: &[&str]) {
    let one = on_threads(args, 1);
    assert!(one.0 == Some(0) || one.0 == Some(1), "{args:?}: {one:?}");
    for threads in [2, 8] {
        let other = on_threads(args, threads);
        assert!(
            other == one,
            "{args:?} on {threads} threads differs from 1 thread"
        );
    }
}

#[test]
fn plan_is_the_same_on_1_2_and_8_threads() {
    // A generous time limit: a search cut short by the clock is not expected to repeat.
    assert_same_on_1_2_8_threads(&["plan", &fixture("s1_paper.json"), "--time-limit", "600"]);
}

#[test]
fn run_is_the_same_on_1_2_and_8_threads() {
    // The story's walk with a small swarm: it reconfigures several times (each swarm may
    // spread over the threads) before a segment it cannot serve.
    let text = std::fs::read_to_string(fixture("s1_story.json")).unwrap();
    let mut v: Value = serde_json::from_str(&text).unwrap();
    v["reconfig"]["particles"] = 10.into();
    v["reconfig"]["iterations"] = 20.into();
    let dir = std::env::temp_dir().join(format!("cdpr-determinism-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("story-small-swarm.json");
    std::fs::write(&file, v.to_string()).unwrap();
    let args = ["run", file.to_str().unwrap(), "--time-limit", "600"];
    let (_, out) = on_threads(&args, 1);
    let walked = out["segments"].as_array().map_or(0, Vec::len)
        + out["failure"]["segment"].as_u64().unwrap_or(0) as usize;
    assert!(walked > 5, "the walk should get somewhere: {out}");
    assert_same_on_1_2_8_threads(&args);
}

#[test]
fn workspace_is_the_same_on_1_2_and_8_threads() {
    assert_same_on_1_2_8_threads(&[
        "workspace",
        &fixture("s2_ipanema1.json"),
        "--grid",
        "6,6,6",
        "--condition",
        "static,wrench-closure",
    ]);
}
