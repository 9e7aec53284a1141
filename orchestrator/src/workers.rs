//! Episodes on worker threads: one system (set of FMU instances) per worker, the items dealt
//! round-robin, the results back in the items' order (so that timing never changes a result),
//! and a fresh system loaded when an item's failure consumed one. The search's generations and
//! the robustness report's trials both run here.

use crate::system::System;

/// One item's run on a worker's system: its result and the system back (an error consumes it).
pub type Run<'a, T, R> = dyn Fn(System, &T) -> Result<(R, System), String> + Sync + 'a;

/// Run `run(system, item)` for every item on `systems.len()` workers (at least one; the systems
/// come back into `systems`). An item whose run fails gets its error; the worker then loads a
/// fresh system with `load`, and if that fails too its remaining items are left unrun.
pub fn on_workers<T: Sync, R: Send>(
    systems: &mut Vec<System>,
    items: &[T],
    load: &(dyn Fn() -> Result<System, String> + Sync),
    run: &Run<T, R>,
) -> Vec<Result<R, String>> {
    let workers = systems.len().max(1);
    let mut results: Vec<Option<Result<R, String>>> = (0..items.len()).map(|_| None).collect();
    let mut pool: Vec<Option<System>> = systems.drain(..).map(Some).collect();
    std::thread::scope(|scope| {
        let chunks: Vec<Vec<usize>> = (0..workers)
            .map(|w| (w..items.len()).step_by(workers).collect())
            .collect();
        let handles: Vec<_> = chunks
            .into_iter()
            .zip(pool.iter_mut())
            .map(|(idx, slot)| {
                let mut system = slot.take().expect("one system per worker");
                scope.spawn(move || {
                    let mut out = Vec::new();
                    for i in idx {
                        match run(system, &items[i]) {
                            Ok((r, back)) => {
                                system = back;
                                out.push((i, Ok(r)));
                            }
                            Err(e) => {
                                out.push((i, Err(e)));
                                // the system was consumed by the failure: load a fresh one
                                match load() {
                                    Ok(s) => system = s,
                                    Err(e) => return (out, Err(e)),
                                }
                            }
                        }
                    }
                    (out, Ok(system))
                })
            })
            .collect();
        for (h, slot) in handles.into_iter().zip(pool.iter_mut()) {
            let (out, system) = h
                .join()
                .unwrap_or_else(|_| (Vec::new(), Err("a worker panicked".into())));
            for (i, r) in out {
                results[i] = Some(r);
            }
            if let Ok(s) = system {
                *slot = Some(s);
            }
        }
    });
    systems.extend(pool.into_iter().flatten());
    results
        .into_iter()
        .map(|r| r.unwrap_or_else(|| Err("not run (a worker failed)".into())))
        .collect()
}
