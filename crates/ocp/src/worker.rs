//! One helper thread that evaluates a share of the stages' dynamics derivatives while the
//! solver's thread does the rest (the stages are independent; on a 2-core vehicle computer
//! this halves the largest part of an MPC solve).
//!
//! The thread is created with the solver and sleeps on a condition variable between jobs.
//! [`Worker::join`] hands it a closure that borrows from the caller's stack and does not
//! return before the helper is done with it (also when the caller's own share panics), which
//! is what makes the borrow sound. Handing over a job allocates nothing.

use std::cell::Cell;
use std::panic::{catch_unwind, resume_unwind, AssertUnwindSafe};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Condvar, Mutex, MutexGuard};
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

/// How long either side spins on the flags before it sleeps on the condition variable: a
/// wake-up through the kernel costs tens of µs, more than a stage evaluation, and the gap
/// between two evaluations of one solve (a factorisation and a line search) is about this.
const SPIN: Duration = Duration::from_micros(200);

/// Spin until `flag` is set or `SPIN` has passed; true if it was set.
fn spin_until(flag: &AtomicBool) -> bool {
    let start = Instant::now();
    loop {
        for _ in 0..64 {
            if flag.load(Ordering::Acquire) {
                return true;
            }
            std::hint::spin_loop();
        }
        if start.elapsed() > SPIN {
            return flag.load(Ordering::Acquire);
        }
    }
}

/// A type-erased job: `run(ctx)` calls the closure stored at `ctx`.
#[derive(Clone, Copy)]
struct Job {
    run: unsafe fn(*const ()),
    ctx: *const (),
}

// SAFETY: `ctx` points to a `Context` on the stack of the thread in `Worker::join`, which
// does not return (nor unwind past it) before the helper has signalled that the job is done;
// the closure in it is `Send` and its result is `Send`.
unsafe impl Send for Job {}

#[derive(Default)]
struct Slot {
    job: Option<Job>,
    shutdown: bool,
}

#[derive(Default)]
struct Shared {
    slot: Mutex<Slot>,
    wake: Condvar,
    finished: Condvar,
    /// `slot.job.is_some()`, readable without the lock by the spinning helper.
    pending: AtomicBool,
    /// The last job has finished (stored under the lock, so the condition variable's
    /// waiter cannot miss it; read without it while spinning).
    done: AtomicBool,
}

fn lock(shared: &Shared) -> MutexGuard<'_, Slot> {
    // a panic in a job is caught before it could poison the lock
    shared.slot.lock().unwrap_or_else(|e| e.into_inner())
}

/// The helper thread.
pub(crate) struct Worker {
    shared: Arc<Shared>,
    handle: Option<JoinHandle<()>>,
}

impl std::fmt::Debug for Worker {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("Worker")
    }
}

struct Context<F, R> {
    f: Cell<Option<F>>,
    out: Cell<Option<std::thread::Result<R>>>,
}

/// Run the closure of the `Context<F, R>` at `ctx` and store its result (or its panic).
unsafe fn call<F: FnOnce() -> R, R>(ctx: *const ()) {
    // SAFETY: `ctx` is the `Context<F, R>` that `Worker::join` keeps alive until it sees
    // `done`; only this thread touches its cells until then.
    let c = unsafe { &*(ctx as *const Context<F, R>) };
    if let Some(f) = c.f.take() {
        c.out.set(Some(catch_unwind(AssertUnwindSafe(f))));
    }
}

/// Waits for the helper's job on drop, so no exit from `join` leaves it running.
struct WaitDone<'a>(&'a Shared);

impl Drop for WaitDone<'_> {
    fn drop(&mut self) {
        if spin_until(&self.0.done) {
            return;
        }
        let mut s = lock(self.0);
        while !self.0.done.load(Ordering::Acquire) {
            s = self.0.finished.wait(s).unwrap_or_else(|e| e.into_inner());
        }
    }
}

impl Worker {
    /// Start the helper thread.
    pub(crate) fn spawn() -> std::io::Result<Worker> {
        let shared = Arc::new(Shared::default());
        let theirs = Arc::clone(&shared);
        let handle = std::thread::Builder::new()
            .name("ocp-stages".into())
            .spawn(move || run(&theirs))?;
        Ok(Worker {
            shared,
            handle: Some(handle),
        })
    }

    /// Run `theirs` on the helper thread and `mine` on this one; return both results once
    /// both are done. A panic in either is resumed here, after both have finished.
    pub(crate) fn join<A, B, RA, RB>(&self, mine: A, theirs: B) -> (RA, RB)
    where
        A: FnOnce() -> RA,
        B: FnOnce() -> RB + Send,
        RB: Send,
    {
        let ctx = Context {
            f: Cell::new(Some(theirs)),
            out: Cell::new(None),
        };
        {
            let mut s = lock(&self.shared);
            self.shared.done.store(false, Ordering::Release);
            s.job = Some(Job {
                run: call::<B, RB>,
                ctx: &ctx as *const Context<B, RB> as *const (),
            });
            self.shared.pending.store(true, Ordering::Release);
        }
        self.shared.wake.notify_one();
        let wait = WaitDone(&self.shared);
        let ra = catch_unwind(AssertUnwindSafe(mine));
        drop(wait);
        let rb = ctx.out.take().expect("the helper ran the job");
        match (ra, rb) {
            (Ok(a), Ok(b)) => (a, b),
            (Err(p), _) | (_, Err(p)) => resume_unwind(p),
        }
    }
}

fn run(shared: &Shared) {
    loop {
        spin_until(&shared.pending);
        let job = {
            let mut s = lock(shared);
            loop {
                if let Some(job) = s.job.take() {
                    shared.pending.store(false, Ordering::Release);
                    break job;
                }
                if s.shutdown {
                    return;
                }
                s = shared.wake.wait(s).unwrap_or_else(|e| e.into_inner());
            }
        };
        // SAFETY: see `Job`.
        unsafe { (job.run)(job.ctx) };
        {
            let _slot = lock(shared);
            shared.done.store(true, Ordering::Release);
        }
        shared.finished.notify_one();
    }
}

impl Drop for Worker {
    fn drop(&mut self) {
        lock(&self.shared).shutdown = true;
        self.shared.wake.notify_one();
        if let Some(h) = self.handle.take() {
            let _ = h.join();
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn both_halves_run_and_borrow_from_the_stack() {
        let w = Worker::spawn().unwrap();
        for round in 0..200 {
            let mut left = vec![0u64; 64];
            let mut right = vec![0u64; 64];
            let (a, b) = w.join(
                || {
                    left.iter_mut()
                        .enumerate()
                        .for_each(|(i, v)| *v = i as u64 + round);
                    1
                },
                || {
                    right
                        .iter_mut()
                        .enumerate()
                        .for_each(|(i, v)| *v = 2 * i as u64 + round);
                    2
                },
            );
            assert_eq!((a, b), (1, 2));
            assert!(left.iter().enumerate().all(|(i, v)| *v == i as u64 + round));
            assert!(right
                .iter()
                .enumerate()
                .all(|(i, v)| *v == 2 * i as u64 + round));
        }
    }

    #[test]
    fn a_panic_on_either_side_comes_back_after_both_finish() {
        let w = Worker::spawn().unwrap();
        let finished = std::sync::atomic::AtomicBool::new(false);
        let r = catch_unwind(AssertUnwindSafe(|| {
            w.join(
                || panic!("mine"),
                || {
                    std::thread::sleep(std::time::Duration::from_millis(20));
                    finished.store(true, std::sync::atomic::Ordering::SeqCst);
                },
            )
        }));
        assert!(r.is_err());
        assert!(finished.load(std::sync::atomic::Ordering::SeqCst));
        let r = catch_unwind(AssertUnwindSafe(|| {
            w.join(|| 1, || -> i32 { panic!("theirs") })
        }));
        assert!(r.is_err());
        // and the helper still works
        assert_eq!(w.join(|| 3, || 4), (3, 4));
    }
}

/// A solver's optional helper. Cloning a solver starts a helper of its own for the clone (two
/// solvers never share one); if the thread cannot be started, the clone evaluates serially,
/// which gives the same numbers.
#[derive(Debug, Default)]
pub(crate) struct Helper(pub(crate) Option<Worker>);

impl Clone for Helper {
    fn clone(&self) -> Self {
        Helper(self.0.as_ref().and_then(|_| Worker::spawn().ok()))
    }
}
