//! Stages 1 and 4 of the taut pass ([`super`]): string pulling and the shortcuts that
//! drop the waypoints a straight valid piece can skip, greedy from the far end or
//! galloping.

use crate::path::Path;
use crate::validity::MotionValidator;

/// Forward then backward greedy shortcutting.
fn shortcut_both_ways<M: MotionValidator + ?Sized>(p: &Path, validator: &M) -> Path {
    let mut q = p.shortcut(validator);
    q.waypoints.reverse();
    let mut q = q.shortcut(validator);
    q.waypoints.reverse();
    q
}

/// Drops the waypoints a valid straight piece can skip, galloping forward: from waypoint
/// `i`, the skips `j = i + 2, i + 4, i + 8, …` are tried while the validator accepts
/// them, then the last accepted and the first rejected are bisected. A taut path is
/// straight between its bends, so this checks `O(log)` short pieces per kept waypoint
/// where [`Path::shortcut`] tries every later waypoint from the far end (long pieces
/// that sweep much of the scene). Never longer (triangle inequality); every piece of
/// the result was accepted, or is a piece of `p`.
fn gallop_shortcut<M: MotionValidator + ?Sized>(p: &Path, validator: &M) -> Path {
    let w = &p.waypoints;
    if w.len() <= 2 {
        return p.clone();
    }
    let last = w.len() - 1;
    let mut out = vec![w[0]];
    let mut i = 0;
    while i < last {
        // `good`: a skip known valid (a piece of `p` itself), `bad`: one rejected.
        let (mut good, mut bad) = (i + 1, None);
        let mut skip = 2;
        while bad.is_none() && good < last {
            let j = (i + skip).min(last);
            if validator.check_motion(&w[i], &w[j]) {
                good = j;
            } else {
                bad = Some(j);
            }
            skip *= 2;
        }
        if let Some(mut bad) = bad {
            while bad - good > 1 {
                let mid = good + (bad - good) / 2;
                if validator.check_motion(&w[i], &w[mid]) {
                    good = mid;
                } else {
                    bad = mid;
                }
            }
        }
        out.push(w[good]);
        i = good;
    }
    Path::new(out)
}

/// Stage 1: string pulling over pieces of at most `piece`, while it gains over 1e-9 m.
/// Also the class estimate of [`crate::class_choice`].
pub(crate) fn string_pull<M: MotionValidator + ?Sized>(
    p: &Path,
    validator: &M,
    piece: f64,
    rounds: usize,
) -> Path {
    string_pull_by(p, validator, piece, rounds, false)
}

/// A shortcut forward, then backward: galloping ([`gallop_shortcut`]) when `gallop`,
/// else from the far end ([`shortcut_both_ways`]).
pub(super) fn shortcut_by<M: MotionValidator + ?Sized>(
    p: &Path,
    validator: &M,
    gallop: bool,
) -> Path {
    if !gallop {
        return shortcut_both_ways(p, validator);
    }
    let forward = gallop_shortcut(p, validator);
    let mut backward = Path::new(forward.waypoints.into_iter().rev().collect());
    backward = gallop_shortcut(&backward, validator);
    backward.waypoints.reverse();
    backward
}

/// [`string_pull`], its shortcuts galloping ([`gallop_shortcut`], forward then backward)
/// when `gallop`, else from the far end ([`Path::shortcut`]).
pub(super) fn string_pull_by<M: MotionValidator + ?Sized>(
    p: &Path,
    validator: &M,
    piece: f64,
    rounds: usize,
    gallop: bool,
) -> Path {
    let both_ways = |q: &Path| shortcut_by(q, validator, gallop);
    let mut best = both_ways(p);
    for _ in 0..rounds {
        let next = both_ways(&best.discretise(piece));
        if next.length() < best.length() - 1e-9 {
            best = next;
        } else {
            break;
        }
    }
    best
}
