//! What the closed loop and the server share: the requests on their way to the loop, and
//! whether `pause` and `resume` are taken.
//!
//! Guarantees: at most [`REQUEST_QUEUE`] requests wait; a full queue or a refused pause is an
//! error for the client's reply, never a wait; the server holds the queue's mutex only to push
//! one request and the loop only to drain it, and a poisoned mutex still gives its queue.

use std::collections::VecDeque;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Mutex, MutexGuard};

use super::request::{Request, RequestError};

/// Requests held for the closed loop before new ones are refused.
pub const REQUEST_QUEUE: usize = 1024;

/// The queue of requests and the pause switch.
pub(crate) struct Shared {
    requests: Mutex<VecDeque<Request>>,
    /// `pause` and `resume` are taken (else refused with [`RequestError::NotPausable`]).
    pausable: AtomicBool,
}

impl Shared {
    /// An empty queue, `pause` and `resume` taken.
    pub(crate) fn new() -> Self {
        Self {
            requests: Mutex::new(VecDeque::new()),
            pausable: AtomicBool::new(true),
        }
    }

    fn queue(&self) -> MutexGuard<'_, VecDeque<Request>> {
        match self.requests.lock() {
            Ok(queue) => queue,
            Err(poisoned) => poisoned.into_inner(),
        }
    }

    /// Queues `request` for the loop, or says why not.
    pub(crate) fn accept(&self, request: Request) -> Result<(), RequestError> {
        if matches!(request, Request::Pause | Request::Resume)
            && !self.pausable.load(Ordering::Relaxed)
        {
            return Err(RequestError::NotPausable);
        }
        let mut queue = self.queue();
        if queue.len() >= REQUEST_QUEUE {
            return Err(RequestError::QueueFull);
        }
        queue.push_back(request);
        Ok(())
    }

    /// The requests queued since the last call, oldest first.
    pub(crate) fn drain(&self) -> Vec<Request> {
        self.queue().drain(..).collect()
    }

    /// Whether `pause` and `resume` are taken from now on.
    pub(crate) fn set_pausable(&self, pausable: bool) {
        self.pausable.store(pausable, Ordering::Relaxed);
    }
}
