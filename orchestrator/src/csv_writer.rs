//! A run's `signals.csv`, formatted and written on a thread of its own: the simulation hands
//! over each row's numbers and goes on stepping (formatting 500 floats a row was a third of a
//! run on one core; on two cores it now overlaps the simulation). Floats are written with
//! `ryu` (the shortest form that reads back to the same bits, as `Display`, ≈ 3× faster); the
//! file is the same byte for byte as when written in line. Rows travel in blocks: a message per
//! row woke the writer 1 000 times per simulated second, and the wake-ups were a tenth of a run.

use std::io::Write;
use std::path::Path;
use std::sync::mpsc::{sync_channel, Receiver, Sender, SyncSender};
use std::thread::JoinHandle;

/// Blocks in flight before the simulation waits for the writer.
const QUEUE: usize = 8;
/// Rows per block.
const BLOCK_ROWS: usize = 64;

enum Message {
    /// the numbers of whole rows, one after the other (recycled through the pool)
    Rows(Vec<f64>),
    /// flush the file, then answer
    Flush(SyncSender<Result<(), String>>),
}

/// The simulation's end of the writer.
pub struct CsvWriter {
    to_writer: SyncSender<Message>,
    /// empty blocks coming back, so that a block costs no allocation
    pool: Receiver<Vec<f64>>,
    /// the rows not sent yet
    block: Vec<f64>,
    thread: Option<JoinHandle<Result<(), String>>>,
    columns: usize,
}

impl CsvWriter {
    /// Create `path` with the header `time,<names>`.
    pub fn create(path: &Path, names: &[String]) -> Result<CsvWriter, String> {
        let file = std::fs::File::create(path).map_err(|e| format!("cannot write {}: {e}", path.display()))?;
        let mut file = std::io::BufWriter::with_capacity(1 << 20, file);
        writeln!(file, "time,{}", names.join(",")).map_err(|e| format!("writing the signals: {e}"))?;
        let (to_writer, inbox) = sync_channel::<Message>(QUEUE);
        let (give_back, pool) = std::sync::mpsc::channel::<Vec<f64>>();
        let columns = names.len() + 1;
        let thread = std::thread::Builder::new()
            .name("signals.csv".into())
            .spawn(move || write_rows(file, columns, inbox, give_back))
            .map_err(|e| format!("cannot start the signal writer: {e}"))?;
        Ok(CsvWriter {
            to_writer,
            pool,
            block: Vec::with_capacity(columns * BLOCK_ROWS),
            thread: Some(thread),
            columns,
        })
    }

    /// Queue one row: `time`, then the values in the header's order (one per name).
    pub fn row(&mut self, time: f64, values: impl Iterator<Item = f64>) -> Result<(), String> {
        let before = self.block.len();
        self.block.push(time);
        self.block.extend(values);
        if self.block.len() - before != self.columns {
            self.block.truncate(before);
            return Err(format!("a row of signals.csv needs {} values", self.columns));
        }
        if self.block.len() >= self.columns * BLOCK_ROWS {
            self.send_block()?;
        }
        Ok(())
    }

    /// Hand the rows queued here to the writer.
    fn send_block(&mut self) -> Result<(), String> {
        if self.block.is_empty() {
            return Ok(());
        }
        let mut next = self.pool.try_recv().unwrap_or_default();
        next.clear();
        let block = std::mem::replace(&mut self.block, next);
        self.to_writer.send(Message::Rows(block)).map_err(|_| self.failure())
    }

    /// Every row queued so far is in the file.
    pub fn flush(&mut self) -> Result<(), String> {
        self.send_block()?;
        let (answer, done) = sync_channel(1);
        self.to_writer
            .send(Message::Flush(answer))
            .map_err(|_| self.failure())?;
        done.recv().map_err(|_| self.failure())?
    }

    /// Write what is queued and end the writer.
    pub fn finish(mut self) -> Result<(), String> {
        self.flush()?;
        self.join()
    }

    /// End the writer: its inbox closes (what is queued is still written), and it is awaited.
    fn join(&mut self) -> Result<(), String> {
        if self.thread.is_some() && !self.block.is_empty() {
            let block = std::mem::take(&mut self.block);
            let _ = self.to_writer.send(Message::Rows(block));
        }
        let (closed, _) = sync_channel(0);
        drop(std::mem::replace(&mut self.to_writer, closed));
        match self.thread.take() {
            Some(t) => t.join().unwrap_or_else(|_| Err("the signal writer panicked".into())),
            None => Ok(()),
        }
    }

    /// Why the writer stopped (it ends early only on an error).
    fn failure(&mut self) -> String {
        self.join().err().unwrap_or_else(|| "the signal writer stopped".into())
    }
}

impl Drop for CsvWriter {
    fn drop(&mut self) {
        // a run that ends early still leaves every row it queued in the file
        let _ = self.join();
    }
}

fn write_rows(
    mut file: std::io::BufWriter<std::fs::File>,
    columns: usize,
    inbox: Receiver<Message>,
    give_back: Sender<Vec<f64>>,
) -> Result<(), String> {
    let mut number = ryu::Buffer::new();
    let mut line = String::new();
    let fail = |e: std::io::Error| format!("writing the signals: {e}");
    for message in inbox {
        match message {
            Message::Rows(block) => {
                for row in block.chunks(columns) {
                    line.clear();
                    for (i, &v) in row.iter().enumerate() {
                        if i > 0 {
                            line.push(',');
                        }
                        line.push_str(number.format(v));
                    }
                    line.push('\n');
                    file.write_all(line.as_bytes()).map_err(fail)?;
                }
                let _ = give_back.send(block);
            }
            Message::Flush(answer) => {
                let result = file.flush().map_err(fail);
                let _ = answer.send(result.clone());
                result?;
            }
        }
    }
    file.flush().map_err(fail)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_writer_dropped_mid_block_leaves_every_row_and_a_short_row_is_refused() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("signals.csv");
        let mut w = CsvWriter::create(&path, &["a".into()]).unwrap();
        let rows = 3 * BLOCK_ROWS + 5;
        for k in 0..rows {
            w.row(k as f64, std::iter::once(-(k as f64))).unwrap();
        }
        let e = w.row(0.0, std::iter::empty()).unwrap_err();
        assert!(e.contains("needs 2 values"), "{e}");
        drop(w);
        let text = std::fs::read_to_string(&path).unwrap();
        assert_eq!(text.lines().count(), 1 + rows);
        assert_eq!(
            text.lines().last(),
            Some(format!("{}.0,-{}.0", rows - 1, rows - 1).as_str())
        );
    }

    #[test]
    fn rows_arrive_in_order_and_read_back_bit_for_bit() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("signals.csv");
        let mut w = CsvWriter::create(&path, &["a".into(), "b".into()]).unwrap();
        let values = [0.1, -2.5e-300, f64::MIN_POSITIVE, 1.0 / 3.0];
        for (k, v) in values.iter().enumerate() {
            w.row(k as f64 * 1e-3, [*v, -v].into_iter()).unwrap();
        }
        w.flush().unwrap();
        let text = std::fs::read_to_string(&path).unwrap();
        assert_eq!(
            text.lines().count(),
            1 + values.len(),
            "flushed: every row is in the file"
        );
        w.finish().unwrap();
        let mut lines = text.lines();
        assert_eq!(lines.next(), Some("time,a,b"));
        for (k, line) in lines.enumerate() {
            let cells: Vec<f64> = line.split(',').map(|c| c.parse().unwrap()).collect();
            assert_eq!(cells, [k as f64 * 1e-3, values[k], -values[k]]);
        }
    }
}
