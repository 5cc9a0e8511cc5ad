//! A progress line on stderr for long scans: `\r` + `done/total poses (p %)`, drawn only
//! when stderr is a terminal and the run has lasted more than a second, so pipes, files and
//! short runs see nothing.

use std::io::{IsTerminal, Write};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

/// How long a run goes before the line appears.
const DELAY: Duration = Duration::from_secs(1);
/// How often the line is redrawn.
const PERIOD: Duration = Duration::from_millis(200);

/// The counter a scan increments and the thread that draws it.
#[derive(Debug)]
pub struct Progress {
    /// Poses done (the scan adds to it).
    pub done: Arc<AtomicUsize>,
    stop: Arc<AtomicBool>,
    thread: Option<JoinHandle<()>>,
}

impl Progress {
    /// Starts watching a scan of `total` poses (no thread when stderr is not a terminal).
    pub fn start(total: usize) -> Self {
        let done = Arc::new(AtomicUsize::new(0));
        let stop = Arc::new(AtomicBool::new(false));
        let thread = std::io::stderr().is_terminal().then(|| {
            let (done, stop) = (Arc::clone(&done), Arc::clone(&stop));
            std::thread::spawn(move || draw(&done, &stop, total))
        });
        Progress { done, stop, thread }
    }

    /// Stops the line and clears it.
    pub fn finish(mut self) {
        self.stop.store(true, Ordering::Relaxed);
        if let Some(t) = self.thread.take() {
            let _ = t.join();
        }
    }
}

fn draw(done: &AtomicUsize, stop: &AtomicBool, total: usize) {
    let start = Instant::now();
    let mut drawn = false;
    while !stop.load(Ordering::Relaxed) {
        std::thread::sleep(PERIOD);
        if start.elapsed() < DELAY || stop.load(Ordering::Relaxed) {
            continue;
        }
        let d = done.load(Ordering::Relaxed).min(total);
        let share = 100.0 * d as f64 / total.max(1) as f64;
        let mut err = std::io::stderr().lock();
        let _ = write!(err, "\r{d}/{total} poses ({share:.0} %)");
        let _ = err.flush();
        drawn = true;
    }
    if drawn {
        let mut err = std::io::stderr().lock();
        let _ = write!(err, "\r{:60}\r", "");
        let _ = err.flush();
    }
}
