//! Resource budgets: one mechanism for every layer that runs untrusted
//! input — the interpreter, the algebra, the grader.
//!
//! A [`Limits`] value says how much may be spent: wall time, interpreter
//! steps (loop iterations and calls), user-function recursion depth,
//! expression nesting, terms of an expansion, the exponent an exact power
//! may have (which bounds the bit length of exact numbers), array
//! elements, output bytes, and memory (the bytes the thread allocated
//! since the budget began, counted by the allocator of the
//! `odelab-memory` crate, the one place that needs `unsafe`).
//! There is one preset per mode —
//! [`Limits::GENEROUS`] for the REPL and scripts (no clock, no step count;
//! Ctrl-C stops them), [`Limits::GRADING`] for untrusted answers and
//! scripts run with `--budget grading` — and [`within`] runs a closure
//! under a set of limits on the current thread.
//!
//! Budgets nest and only ever tighten: inside `within(inner, ..)` each
//! limit is the smaller of the inner and the enclosing one, and a
//! deadline is never extended. Code that spends reads [`limits`] (sizes)
//! or calls [`step`], [`output`] and [`expired`] (counters); the first
//! limit hit is remembered ([`exhausted`]) until the enclosing `within`
//! returns, so a loop that ignores one error still stops at the next
//! check.
//!
//! The caps of `GENEROUS` are also the hard caps: they keep recursion
//! inside the interpreter's 256 MiB stack, so no mode may raise them.
//!
//! Owns: the limits, the thread-local counters and the deadline, and the
//! error saying which limit was hit. It must not decide anything about
//! expressions or values, and depends on no other layer.

use std::cell::Cell;
use std::fmt;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

/// Set by the Ctrl-C handler. The interpreter clears it when it stops a
/// script; until then every budget counts as spent, so a long algebra
/// operation (which only asks [`expired`]) stops too.
pub static INTERRUPTED: AtomicBool = AtomicBool::new(false);

/// Every allocation of the program is counted, per thread, so that a
/// budget can bound memory (see the `odelab-memory` crate).
#[global_allocator]
static ALLOCATOR: odelab_memory::Counting = odelab_memory::Counting;

/// How much a computation may spend. `None` means no limit.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Limits {
    /// The mode's name, for error messages ("grading").
    pub mode: &'static str,
    /// Wall-clock time.
    pub wall: Option<Duration>,
    /// Interpreter steps: loop iterations and function calls.
    pub steps: Option<u64>,
    /// Depth of user-function calls.
    pub recursion: usize,
    /// Nesting depth of an expression (source or algebra tree).
    pub depth: u32,
    /// Terms of one expansion.
    pub terms: usize,
    /// Nodes of an expression built step by step (an n-th derivative).
    pub nodes: usize,
    /// Largest integer exponent of an exact power (`2^e`, `x^e` expanded):
    /// with bases of bounded size this bounds the bits of exact numbers.
    pub exponent: u64,
    /// Elements of one array.
    pub elements: usize,
    /// Bytes a script may print.
    pub output_bytes: Option<u64>,
    /// Bytes the thread may allocate (net of frees) while the budget is
    /// in force.
    pub memory: Option<u64>,
}

impl Limits {
    /// The REPL and `odelab run`: sizes as large as memory and stack allow,
    /// no clock and no step count (Ctrl-C stops a loop).
    pub const GENEROUS: Limits = Limits {
        mode: "default",
        wall: None,
        steps: None,
        recursion: 256,
        depth: 2_000,
        terms: 20_000,
        nodes: 1_000_000,
        exponent: 10_000,
        elements: 1 << 28,
        output_bytes: None,
        memory: Some(8 << 30),
    };

    /// Untrusted input: a student's answer, or a script run with
    /// `--budget grading`. Two seconds and ten million steps are far more
    /// than any course exercise needs and far less than a marking run can
    /// afford to lose to one answer.
    pub const GRADING: Limits = Limits {
        mode: "grading",
        wall: Some(Duration::from_secs(2)),
        steps: Some(10_000_000),
        recursion: 64,
        depth: 500,
        terms: 5_000,
        nodes: 200_000,
        exponent: 1_000,
        elements: 1 << 22,
        output_bytes: Some(1 << 20),
        memory: Some(256 << 20),
    };

    /// The preset called `name`, for the command line.
    pub fn named(name: &str) -> Option<Limits> {
        match name {
            "default" => Some(Limits::GENEROUS),
            "grading" => Some(Limits::GRADING),
            _ => None,
        }
    }

    /// These limits with another wall-clock allowance.
    pub const fn with_wall(self, wall: Duration) -> Limits {
        Limits {
            wall: Some(wall),
            ..self
        }
    }

    /// Each limit the smaller of the two (the mode's name from `self`).
    fn tighten(self, other: Limits) -> Limits {
        fn least<T: Ord>(a: Option<T>, b: Option<T>) -> Option<T> {
            match (a, b) {
                (Some(a), Some(b)) => Some(a.min(b)),
                (a, b) => a.or(b),
            }
        }
        Limits {
            mode: self.mode,
            wall: least(self.wall, other.wall),
            steps: least(self.steps, other.steps),
            recursion: self.recursion.min(other.recursion),
            depth: self.depth.min(other.depth),
            terms: self.terms.min(other.terms),
            nodes: self.nodes.min(other.nodes),
            exponent: self.exponent.min(other.exponent),
            elements: self.elements.min(other.elements),
            output_bytes: least(self.output_bytes, other.output_bytes),
            memory: least(self.memory, other.memory),
        }
    }
}

/// Which limit was hit.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Exhausted {
    /// The wall-clock allowance.
    Time {
        /// The allowance.
        limit: Duration,
        /// The mode.
        mode: &'static str,
    },
    /// Interpreter steps.
    Steps {
        /// The allowance.
        limit: u64,
        /// The mode.
        mode: &'static str,
    },
    /// Output bytes.
    Output {
        /// The allowance.
        limit: u64,
        /// The mode.
        mode: &'static str,
    },
    /// Memory allocated.
    Memory {
        /// The allowance in bytes.
        limit: u64,
        /// The mode.
        mode: &'static str,
    },
    /// An expression about to be built would pass the node limit.
    Nodes {
        /// The allowance.
        limit: usize,
        /// The mode.
        mode: &'static str,
    },
    /// Ctrl-C.
    Interrupted,
}

impl fmt::Display for Exhausted {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            Exhausted::Time { limit, mode } => write!(
                f,
                "time limit of {} exceeded (the {mode} budget)",
                seconds(limit)
            ),
            Exhausted::Steps { limit, mode } => write!(
                f,
                "more than {limit} loop iterations and calls (the {mode} budget): \
                 does a loop never end?"
            ),
            Exhausted::Output { limit, mode } => write!(
                f,
                "output larger than {limit} bytes (the {mode} budget); the rest was not printed"
            ),
            Exhausted::Memory { limit, mode } => {
                write!(f, "memory use above {} (the {mode} budget)", bytes(limit))
            }
            Exhausted::Nodes { limit, mode } => write!(
                f,
                "an expression larger than {limit} nodes (the {mode} budget)"
            ),
            Exhausted::Interrupted => write!(f, "Interrupted."),
        }
    }
}

impl std::error::Error for Exhausted {}

/// `2 s`, `0.05 s`.
fn seconds(d: Duration) -> String {
    let s = d.as_secs_f64();
    if s.fract() == 0.0 {
        format!("{s} s")
    } else {
        format!("{} s", (s * 1000.0).round() / 1000.0)
    }
}

/// `256 MiB`, `8 GiB`, `1000 bytes`.
fn bytes(n: u64) -> String {
    const UNITS: [(u64, &str); 3] = [(1 << 30, "GiB"), (1 << 20, "MiB"), (1 << 10, "KiB")];
    for (size, unit) in UNITS {
        if n >= size && n.is_multiple_of(size) {
            return format!("{} {unit}", n / size);
        }
    }
    format!("{n} bytes")
}

/// The state of the budget in force on this thread.
#[derive(Clone, Copy)]
struct State {
    limits: Limits,
    deadline: Option<Instant>,
    /// Steps booked.
    steps: u64,
    /// The countdown's start value: steps of the current batch are
    /// `batch - COUNTDOWN`, booked when it reaches zero.
    batch: u64,
    output: u64,
    /// The thread's allocation count when the budget began.
    memory_base: isize,
    hit: Option<Exhausted>,
    /// Steps between two looks at the clock, adapted to what a step costs
    /// (see [`next_clock_interval`]).
    clock_every: u64,
    /// When the clock was last looked at by [`step`].
    last_look: Option<Instant>,
}

const UNLIMITED: State = State {
    limits: Limits::GENEROUS,
    deadline: None,
    steps: 0,
    batch: 0,
    output: 0,
    memory_base: 0,
    hit: None,
    clock_every: 1,
    last_look: None,
};

thread_local! {
    static STATE: Cell<State> = const { Cell::new(UNLIMITED) };
    /// Steps left in the current batch (see [`step`]).
    static COUNTDOWN: Cell<u64> = const { Cell::new(0) };
    /// Calls of [`expired_now_and_then`] since it last looked.
    static TICKS: Cell<u32> = const { Cell::new(0) };
}

/// [`expired`], looked at only on every 64th call on this thread: for
/// recursions whose single call is cheap but whose whole can grow without
/// bound (the product rule on a product of 773 factors, differentiated
/// twice, asked for 4 GB). Once the budget is spent, every 64th call says
/// so, which cuts every subtree of that many calls.
pub fn expired_now_and_then() -> bool {
    let tick = TICKS.with(|t| {
        let n = t.get().wrapping_add(1);
        t.set(n);
        n
    });
    tick.is_multiple_of(64) && expired()
}

/// How often [`step`] looks at the clock at most (a power of two): the
/// interval for cheap steps.
const CLOCK_EVERY: u64 = 1024;

/// The time [`step`] aims to leave between two looks at the clock.
const CLOCK_TARGET: Duration = Duration::from_millis(5);

/// The next number of steps between looks at the clock, from the last
/// one and the time it took: divided by the power of two just above
/// `took / CLOCK_TARGET` while a batch takes longer than
/// [`CLOCK_TARGET`], doubled back towards [`CLOCK_EVERY`]
/// while it takes under a quarter of it (a budget starts at one step, so
/// cheap steps reach 1024 after ten looks). A loop whose every iteration
/// adds 1 to four million numbers (10 ms) ran 10 s past a 2 s deadline
/// with a fixed 1024; this way it is looked at after every iteration.
fn next_clock_interval(every: u64, took: Duration) -> u64 {
    if took > CLOCK_TARGET {
        let ratio = took.as_nanos() / CLOCK_TARGET.as_nanos().max(1);
        let shift = (128 - ratio.leading_zeros()).min(63);
        (every >> shift).max(1)
    } else if took < CLOCK_TARGET / 4 {
        (every * 2).min(CLOCK_EVERY)
    } else {
        every
    }
}

/// The limits in force on this thread.
pub fn limits() -> Limits {
    STATE.with(|s| s.get().limits)
}

/// The first limit hit since the enclosing [`within`] began, if any.
pub fn exhausted() -> Option<Exhausted> {
    STATE.with(|s| s.get().hit)
}

fn hit(state: &mut State, e: Exhausted) -> Exhausted {
    *state.hit.get_or_insert(e)
}

/// Whether the deadline (if any) has passed, or another limit was hit.
/// Once true it stays true until the enclosing [`within`] returns.
pub fn expired() -> bool {
    STATE.with(|cell| {
        let mut s = cell.get();
        if s.hit.is_some() {
            return true;
        }
        if INTERRUPTED.load(Ordering::Relaxed) {
            hit(&mut s, Exhausted::Interrupted);
            cell.set(s);
            return true;
        }
        if let Some(limit) = s.limits.memory {
            if memory_used(&s) > limit {
                let mode = s.limits.mode;
                hit(&mut s, Exhausted::Memory { limit, mode });
                cell.set(s);
                return true;
            }
        }
        let Some(deadline) = s.deadline else {
            return false;
        };
        if Instant::now() < deadline {
            return false;
        }
        let (limit, mode) = (s.limits.wall.unwrap_or_default(), s.limits.mode);
        hit(&mut s, Exhausted::Time { limit, mode });
        cell.set(s);
        true
    })
}

/// Record that an expression about to be built would pass the node
/// limit: the algebra calls this when it can tell the size of a result
/// before building it (the product rule on a product of 773 factors),
/// and the budget then counts as spent, as it would after a deadline.
pub fn exceed_nodes() {
    STATE.with(|cell| {
        let mut s = cell.get();
        let (limit, mode) = (s.limits.nodes, s.limits.mode);
        hit(&mut s, Exhausted::Nodes { limit, mode });
        cell.set(s);
    });
}

/// Bytes allocated (net) on this thread since the budget began.
fn memory_used(s: &State) -> u64 {
    odelab_memory::allocated()
        .saturating_sub(s.memory_base)
        .max(0) as u64
}

/// Count one interpreter step (a loop iteration or a call); an error once
/// any limit has been hit.
///
/// The hot path is one thread-local countdown: steps are booked into the
/// state (and the step limit and clock looked at) only when it reaches
/// zero, at most every [`CLOCK_EVERY`] steps.
#[inline]
pub fn step() -> Result<(), Exhausted> {
    let left = COUNTDOWN.with(Cell::get);
    if left > 0 {
        COUNTDOWN.with(|c| c.set(left - 1));
        return Ok(());
    }
    book_steps()
}

/// Steps counted so far under the budget in force (booked and pending).
fn steps_used(s: &State) -> u64 {
    s.steps + (s.batch - COUNTDOWN.with(Cell::get))
}

/// The slow path of [`step`]: book the finished batch and this step,
/// check the limits, and start the next batch.
#[cold]
fn book_steps() -> Result<(), Exhausted> {
    STATE.with(|cell| {
        let mut s = cell.get();
        if let Some(e) = s.hit {
            return Err(e);
        }
        s.steps = s.steps.saturating_add(s.batch + 1);
        s.batch = 0;
        let mode = s.limits.mode;
        if let Some(limit) = s.limits.steps {
            if s.steps > limit {
                let e = hit(&mut s, Exhausted::Steps { limit, mode });
                cell.set(s);
                return Err(e);
            }
        }
        cell.set(s);
        let checked = s.deadline.is_some() || s.limits.memory.is_some();
        if checked && expired() {
            return Err(exhausted().unwrap_or(Exhausted::Steps {
                limit: s.steps,
                mode,
            }));
        }
        if checked {
            let now = Instant::now();
            if let Some(last) = s.last_look {
                s.clock_every = next_clock_interval(s.clock_every, now - last);
            }
            s.last_look = Some(now);
        }
        // The next batch: until the clock is due or the steps run out.
        let to_limit = s.limits.steps.map_or(u64::MAX, |l| l - s.steps);
        let to_clock = if checked { s.clock_every - 1 } else { u64::MAX };
        s.batch = to_limit.min(to_clock).min(u64::MAX / 2);
        COUNTDOWN.with(|c| c.set(s.batch));
        cell.set(s);
        Ok(())
    })
}

/// Ask to print `bytes` more; how many of them may be printed (all of
/// them, or what is left of the allowance, after which the limit is hit).
pub fn output(bytes: usize) -> usize {
    STATE.with(|cell| {
        let mut s = cell.get();
        let Some(limit) = s.limits.output_bytes else {
            return bytes;
        };
        let mode = s.limits.mode;
        let left = limit.saturating_sub(s.output);
        let wanted = bytes as u64;
        let allowed = wanted.min(left);
        s.output += allowed;
        if wanted > left {
            hit(&mut s, Exhausted::Output { limit, mode });
        }
        cell.set(s);
        allowed as usize
    })
}

/// Run `f` under `limits` (tightened by any enclosing budget); the result,
/// and the limit that was hit on the way, if any. Counters start at zero
/// against what the enclosing budget has left, and what `f` spends is
/// added to the enclosing counters.
pub fn within<T>(limits: Limits, f: impl FnOnce() -> T) -> (T, Option<Exhausted>) {
    /// Restores the enclosing state however `f` ends (a panic caught
    /// further up must not leave a spent budget behind).
    /// What the inner budget spent is spent from the enclosing one too.
    struct Restore((State, u64));
    impl Drop for Restore {
        fn drop(&mut self) {
            STATE.with(|s| {
                let inner = s.get();
                let (mut outer, countdown) = self.0;
                outer.steps = outer.steps.saturating_add(steps_used(&inner));
                outer.output = outer.output.saturating_add(inner.output);
                s.set(outer);
                COUNTDOWN.with(|c| c.set(countdown));
            });
        }
    }
    let mut outer = STATE.with(Cell::get);
    // Book the enclosing budget's pending steps: the inner one starts
    // with what is left.
    outer.steps = steps_used(&outer);
    outer.batch = 0;
    let _restore = Restore((outer, 0));
    let left = Limits {
        steps: outer.limits.steps.map(|l| l.saturating_sub(outer.steps)),
        output_bytes: outer
            .limits
            .output_bytes
            .map(|l| l.saturating_sub(outer.output)),
        memory: outer
            .limits
            .memory
            .map(|l| l.saturating_sub(memory_used(&outer))),
        ..outer.limits
    };
    let mut limits = limits.tighten(left);
    let mine = limits.wall.map(|w| Instant::now() + w);
    let deadline = match (outer.deadline, mine) {
        (Some(o), Some(m)) if o < m => {
            // The enclosing deadline comes first: report its allowance.
            limits.wall = outer.limits.wall;
            limits.mode = outer.limits.mode;
            Some(o)
        }
        (o, m) => m.or(o),
    };
    STATE.with(|s| {
        s.set(State {
            limits,
            deadline,
            steps: 0,
            batch: 0,
            output: 0,
            memory_base: odelab_memory::allocated(),
            hit: None,
            // From one step, doubling while steps are cheap: the first
            // batch must not be 1024 slow ones.
            clock_every: 1,
            last_look: None,
        })
    });
    COUNTDOWN.with(|c| c.set(0));
    let out = f();
    expired();
    (out, exhausted())
}

/// Time left before the deadline, if one is set.
pub fn remaining() -> Option<Duration> {
    STATE.with(|s| {
        s.get()
            .deadline
            .map(|d| d.saturating_duration_since(Instant::now()))
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn wall(ms: u64) -> Limits {
        Limits::GENEROUS.with_wall(Duration::from_millis(ms))
    }

    #[test]
    fn no_deadline_never_expires() {
        assert!(!expired());
        assert!(remaining().is_none());
        assert_eq!(limits(), Limits::GENEROUS);
    }

    #[test]
    fn a_spent_budget_is_reported_and_then_lifted() {
        let ((), hit) = within(wall(1), || {
            std::thread::sleep(Duration::from_millis(3));
            assert!(expired());
        });
        assert!(matches!(hit, Some(Exhausted::Time { .. })));
        assert!(!expired(), "the deadline ends with `within`");
        let (v, hit) = within(wall(60_000), || 7);
        assert_eq!((v, hit), (7, None));
    }

    #[test]
    fn a_panic_inside_leaves_no_deadline_behind() {
        let caught = std::panic::catch_unwind(|| {
            within(
                Limits::GENEROUS.with_wall(Duration::from_nanos(1)),
                || -> () { panic!("a bug in a check") },
            )
        });
        assert!(caught.is_err());
        assert!(remaining().is_none());
        assert!(!expired());
    }

    #[test]
    fn an_inner_budget_cannot_extend_an_outer_one() {
        let ((), outer) = within(wall(1), || {
            let ((), inner) = within(wall(60_000), || {
                std::thread::sleep(Duration::from_millis(3));
            });
            assert!(
                inner.is_some(),
                "the inner budget inherits the outer deadline"
            );
        });
        assert!(outer.is_some());
    }

    #[test]
    fn sizes_only_tighten() {
        let ((), _) = within(Limits::GRADING, || {
            let ((), _) = within(Limits::GENEROUS, || {
                assert_eq!(limits().depth, Limits::GRADING.depth);
                assert_eq!(limits().steps, Limits::GRADING.steps);
            });
        });
        assert_eq!(limits().depth, Limits::GENEROUS.depth);
    }

    #[test]
    fn steps_stop_at_the_limit_and_stay_stopped() {
        let small = Limits {
            steps: Some(10),
            ..Limits::GENEROUS
        };
        let ((), hit) = within(small, || {
            for _ in 0..10 {
                assert!(step().is_ok());
            }
            let e = step().unwrap_err();
            assert_eq!(e.to_string(), "more than 10 loop iterations and calls (the default budget): does a loop never end?");
            assert!(step().is_err(), "a hit limit stays hit");
        });
        assert!(matches!(hit, Some(Exhausted::Steps { limit: 10, .. })));
        assert!(step().is_ok(), "the default budget counts no steps");
    }

    #[test]
    fn an_inner_budget_spends_from_the_outer_one() {
        let hundred = Limits {
            steps: Some(100),
            ..Limits::GENEROUS
        };
        let ((), outer) = within(hundred, || {
            for _ in 0..60 {
                assert!(step().is_ok());
            }
            let (ok, inner) = within(Limits::GENEROUS, || {
                (0..50).take_while(|_| step().is_ok()).count()
            });
            assert_eq!(ok, 40, "the inner budget has what the outer one left");
            assert!(matches!(inner, Some(Exhausted::Steps { limit: 40, .. })));
            assert!(step().is_err(), "and the outer one is spent too");
        });
        assert!(matches!(outer, Some(Exhausted::Steps { limit: 100, .. })));
    }

    #[test]
    fn the_clock_is_read_by_steps() {
        let ((), hit) = within(wall(1), || {
            std::thread::sleep(Duration::from_millis(3));
            let mut n = 0u64;
            while step().is_ok() {
                n += 1;
                assert!(
                    n <= CLOCK_EVERY,
                    "the clock must be read within {CLOCK_EVERY} steps"
                );
            }
        });
        assert!(matches!(hit, Some(Exhausted::Time { .. })));
    }

    #[test]
    fn slow_steps_look_at_the_clock_more_often() {
        // 20 ms steps against a 5 ms target: the interval starts at one
        // step and is cut back at once, so a 100 ms deadline is seen
        // within a few steps, not 1024.
        let ((), hit) = within(wall(100), || {
            let mut n = 0u64;
            while step().is_ok() {
                n += 1;
                std::thread::sleep(Duration::from_millis(20));
                assert!(n <= 40, "{n} slow steps past a 100 ms deadline");
            }
        });
        assert!(matches!(hit, Some(Exhausted::Time { .. })));
        // Halved per doubling of the time over the target, never below 1;
        // doubled back up to the most for cheap steps.
        let ms = Duration::from_millis;
        assert_eq!(next_clock_interval(1024, ms(20)), 1024 >> 3);
        assert_eq!(next_clock_interval(1024, ms(5_000)), 1);
        assert_eq!(next_clock_interval(4, ms(0)), 8);
        assert_eq!(next_clock_interval(1024, ms(0)), 1024);
        assert_eq!(next_clock_interval(64, ms(3)), 64);
    }

    #[test]
    fn output_is_cut_at_the_allowance() {
        let tiny = Limits {
            output_bytes: Some(10),
            ..Limits::GENEROUS
        };
        let ((), hit) = within(tiny, || {
            assert_eq!(output(6), 6);
            assert_eq!(output(6), 4);
            assert_eq!(output(6), 0);
        });
        assert!(matches!(hit, Some(Exhausted::Output { limit: 10, .. })));
        assert_eq!(output(1_000_000), 1_000_000);
    }

    #[test]
    fn memory_is_counted_net_of_frees_and_nested_budgets_share_it() {
        let four = Limits {
            memory: Some(4 << 20),
            ..Limits::GENEROUS
        };
        let ((), hit) = within(four, || {
            let freed = vec![1u8; 8 << 20];
            drop(freed);
            assert!(!expired(), "freed memory is not charged");
            let kept = vec![1u8; 3 << 20];
            let ((), inner) = within(Limits::GENEROUS, || {
                let left = limits().memory.unwrap_or(u64::MAX);
                assert!(left <= 1 << 20, "the inner budget has what is left: {left}");
                let more = vec![1u8; 2 << 20];
                assert!(expired());
                drop(more);
            });
            assert!(matches!(inner, Some(Exhausted::Memory { .. })));
            drop(kept);
        });
        assert_eq!(hit, None, "the inner budget's allocation was freed again");
        let e = Exhausted::Memory {
            limit: 256 << 20,
            mode: "grading",
        };
        assert_eq!(
            e.to_string(),
            "memory use above 256 MiB (the grading budget)"
        );
        assert_eq!(bytes(1000), "1000 bytes");
        assert_eq!(bytes(8 << 30), "8 GiB");
    }

    #[test]
    fn other_threads_allocations_are_not_charged_to_this_one() {
        let before = odelab_memory::allocated();
        let len = std::thread::spawn(|| vec![0u8; 1 << 24].len()).join();
        assert_eq!(len.ok(), Some(1 << 24));
        let after = odelab_memory::allocated();
        assert!(after - before < 1 << 20, "{}", after - before);
    }

    #[test]
    fn messages_name_the_limit_and_the_mode() {
        let t = Exhausted::Time {
            limit: Duration::from_millis(50),
            mode: "grading",
        };
        assert_eq!(
            t.to_string(),
            "time limit of 0.05 s exceeded (the grading budget)"
        );
        assert_eq!(Limits::named("grading"), Some(Limits::GRADING));
        assert_eq!(Limits::named("nope"), None);
    }
}
