//! A run's signals, encoded and written on a thread of its own: the simulation hands over each
//! row's numbers and goes on stepping (formatting 500 floats a row was a third of a run on one
//! core; on two cores it overlaps the simulation). Rows travel in blocks: a message per row woke
//! the writer 1 000 times per simulated second, and the wake-ups were a tenth of a run.
//!
//! Two formats ([`SignalFormat`]):
//! - `signals.csv`: floats written with `ryu` (the shortest form that reads back to the same
//!   bits, as `Display`, ≈ 3× faster), the same byte for byte as when written in line;
//! - `signals.arrows`: an Arrow IPC stream (the `arrow` crates; pyarrow's `ipc.open_stream`,
//!   `polars.read_ipc_stream`, pandas through pyarrow), one Float64 column per signal, a record
//!   batch per [`BATCH_ROWS`] rows and at every flush. A stream rather than the IPC file format:
//!   a run killed mid-way leaves every batch written before readable (the file format's footer
//!   comes only at the end). The bits are the simulation's, with nothing to format.

use arrow_array::{ArrayRef, Float64Array, RecordBatch};
use arrow_ipc::writer::StreamWriter;
use arrow_schema::{DataType, Field, Schema, SchemaRef};
use std::io::{BufWriter, Write};
use std::path::Path;
use std::sync::mpsc::{sync_channel, Receiver, Sender, SyncSender};
use std::sync::Arc;
use std::thread::JoinHandle;

/// How a run's signals are written (`gait run --signals`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, clap::ValueEnum)]
pub enum SignalFormat {
    /// `signals.csv`, text
    #[default]
    Csv,
    /// `signals.arrows`, an Arrow IPC stream of Float64 columns
    Arrow,
}

impl SignalFormat {
    /// The file a run writes its signals to.
    pub fn file_name(self) -> &'static str {
        match self {
            SignalFormat::Csv => "signals.csv",
            SignalFormat::Arrow => "signals.arrows",
        }
    }
}

/// Rows per Arrow record batch (one simulated second at 1 ms).
pub const BATCH_ROWS: usize = 1000;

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
pub struct SignalWriter {
    to_writer: SyncSender<Message>,
    /// empty blocks coming back, so that a block costs no allocation
    pool: Receiver<Vec<f64>>,
    /// the rows not sent yet
    block: Vec<f64>,
    thread: Option<JoinHandle<Result<(), String>>>,
    columns: usize,
}

impl SignalWriter {
    /// Create `path` in `format` for the columns `time`, then `names`.
    pub fn create(path: &Path, names: &[String], format: SignalFormat) -> Result<SignalWriter, String> {
        let file = std::fs::File::create(path).map_err(|e| format!("cannot write {}: {e}", path.display()))?;
        let file = BufWriter::with_capacity(1 << 20, file);
        let columns = names.len() + 1;
        let encoder: Box<dyn Encoder> = match format {
            SignalFormat::Csv => Box::new(CsvEncoder::new(file, names)?),
            SignalFormat::Arrow => Box::new(ArrowEncoder::new(file, names)?),
        };
        let (to_writer, inbox) = sync_channel::<Message>(QUEUE);
        let (give_back, pool) = std::sync::mpsc::channel::<Vec<f64>>();
        let thread = std::thread::Builder::new()
            .name(format.file_name().into())
            .spawn(move || write_rows(encoder, columns, inbox, give_back))
            .map_err(|e| format!("cannot start the signal writer: {e}"))?;
        Ok(SignalWriter {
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
            return Err(format!("a row of the signals needs {} values", self.columns));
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

impl Drop for SignalWriter {
    fn drop(&mut self) {
        // a run that ends early still leaves every row it queued in the file
        let _ = self.join();
    }
}

/// One format's encoding of the rows, on the writer's thread.
trait Encoder: Send {
    /// Whole rows, one after the other.
    fn rows(&mut self, rows: &[f64], columns: usize) -> Result<(), String>;
    /// Everything given so far in the file.
    fn flush(&mut self) -> Result<(), String>;
    /// The same, and the format's end.
    fn finish(self: Box<Self>) -> Result<(), String>;
}

type File = BufWriter<std::fs::File>;

fn io_failure(e: impl std::fmt::Display) -> String {
    format!("writing the signals: {e}")
}

struct CsvEncoder {
    file: File,
    number: ryu::Buffer,
    line: String,
}

impl CsvEncoder {
    /// The header `time,<names>` written.
    fn new(mut file: File, names: &[String]) -> Result<CsvEncoder, String> {
        writeln!(file, "time,{}", names.join(",")).map_err(io_failure)?;
        Ok(CsvEncoder {
            file,
            number: ryu::Buffer::new(),
            line: String::new(),
        })
    }
}

impl Encoder for CsvEncoder {
    fn rows(&mut self, rows: &[f64], columns: usize) -> Result<(), String> {
        for row in rows.chunks(columns) {
            self.line.clear();
            for (i, &v) in row.iter().enumerate() {
                if i > 0 {
                    self.line.push(',');
                }
                self.line.push_str(self.number.format(v));
            }
            self.line.push('\n');
            self.file.write_all(self.line.as_bytes()).map_err(io_failure)?;
        }
        Ok(())
    }

    fn flush(&mut self) -> Result<(), String> {
        self.file.flush().map_err(io_failure)
    }

    fn finish(mut self: Box<Self>) -> Result<(), String> {
        self.flush()
    }
}

struct ArrowEncoder {
    writer: StreamWriter<File>,
    schema: SchemaRef,
    /// the rows not written yet, a column each
    pending: Vec<Vec<f64>>,
}

impl ArrowEncoder {
    /// The stream's schema written: `time` and each name, Float64, never null.
    fn new(file: File, names: &[String]) -> Result<ArrowEncoder, String> {
        let fields: Vec<Field> = std::iter::once("time")
            .chain(names.iter().map(String::as_str))
            .map(|n| Field::new(n, DataType::Float64, false))
            .collect();
        let schema = Arc::new(Schema::new(fields));
        let writer = StreamWriter::try_new(file, &schema).map_err(io_failure)?;
        Ok(ArrowEncoder {
            writer,
            pending: vec![Vec::with_capacity(BATCH_ROWS); schema.fields().len()],
            schema,
        })
    }

    fn write_batch(&mut self) -> Result<(), String> {
        if self.pending[0].is_empty() {
            return Ok(());
        }
        let arrays: Vec<ArrayRef> = self
            .pending
            .iter_mut()
            .map(|c| Arc::new(Float64Array::from(std::mem::replace(c, Vec::with_capacity(BATCH_ROWS)))) as ArrayRef)
            .collect();
        let batch = RecordBatch::try_new(self.schema.clone(), arrays).map_err(io_failure)?;
        self.writer.write(&batch).map_err(io_failure)
    }
}

impl Encoder for ArrowEncoder {
    fn rows(&mut self, rows: &[f64], columns: usize) -> Result<(), String> {
        for row in rows.chunks(columns) {
            for (column, &v) in self.pending.iter_mut().zip(row) {
                column.push(v);
            }
            if self.pending[0].len() >= BATCH_ROWS {
                self.write_batch()?;
            }
        }
        Ok(())
    }

    fn flush(&mut self) -> Result<(), String> {
        self.write_batch()?;
        self.writer.flush().map_err(io_failure)
    }

    fn finish(mut self: Box<Self>) -> Result<(), String> {
        self.write_batch()?;
        self.writer.finish().map_err(io_failure)
    }
}

fn write_rows(
    mut encoder: Box<dyn Encoder>,
    columns: usize,
    inbox: Receiver<Message>,
    give_back: Sender<Vec<f64>>,
) -> Result<(), String> {
    for message in inbox {
        match message {
            Message::Rows(block) => {
                encoder.rows(&block, columns)?;
                let _ = give_back.send(block);
            }
            Message::Flush(answer) => {
                let result = encoder.flush();
                let _ = answer.send(result.clone());
                result?;
            }
        }
    }
    encoder.finish()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_writer_dropped_mid_block_leaves_every_row_and_a_short_row_is_refused() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("signals.csv");
        let mut w = SignalWriter::create(&path, &["a".into()], SignalFormat::Csv).unwrap();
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
        let mut w = SignalWriter::create(&path, &["a".into(), "b".into()], SignalFormat::Csv).unwrap();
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

    #[test]
    fn an_arrow_stream_reads_back_bit_for_bit_and_a_stream_cut_short_keeps_its_whole_batches() {
        use crate::signals::Signals;
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("signals.arrows");
        let mut w = SignalWriter::create(&path, &["a".into(), "b".into()], SignalFormat::Arrow).unwrap();
        let rows = 3 * BATCH_ROWS + 17;
        let value = |k: usize| (k as f64 * 0.7).sin() * 1e-300_f64.powf(k as f64 % 2.0);
        for k in 0..rows {
            w.row(k as f64 * 1e-3, [value(k), -(k as f64)].into_iter()).unwrap();
        }
        w.finish().unwrap();
        let s = Signals::read(&path).unwrap();
        assert_eq!(s.time.len(), rows);
        for k in 0..rows {
            assert_eq!(s.time[k].to_bits(), (k as f64 * 1e-3).to_bits());
            assert_eq!(s.get("a").unwrap()[k].to_bits(), value(k).to_bits());
            assert_eq!(s.get("b").unwrap()[k], -(k as f64));
        }
        // a run killed while writing its fourth batch: the three before it are read
        let bytes = std::fs::read(&path).unwrap();
        let cut = dir.path().join("cut.arrows");
        std::fs::write(&cut, &bytes[..bytes.len() - 200]).unwrap();
        assert_eq!(Signals::read(&cut).unwrap().time.len(), 3 * BATCH_ROWS);
        // a flush ends a batch, so what a killed run flushed is readable
        let mut w = SignalWriter::create(&path, &["a".into()], SignalFormat::Arrow).unwrap();
        for k in 0..10 {
            w.row(k as f64, std::iter::once(1.0)).unwrap();
        }
        w.flush().unwrap();
        assert_eq!(Signals::read(&path).unwrap().time.len(), 10);
        drop(w);
        // not a stream: named
        std::fs::write(&cut, b"time,a\n0,1\n").unwrap();
        let e = Signals::read(&cut).err().unwrap();
        assert!(e.contains("cut.arrows") && e.contains("not a stream of signals"), "{e}");
    }
}
