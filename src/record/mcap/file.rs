//! The MCAP file itself: records framed with the `mcap` crate's record types (binrw), messages
//! gathered into chunks that are cut at message boundaries and compressed in parallel.
//!
//! Why not `mcap::Writer`: it frames and compresses one message at a time on one thread, about
//! 0.4 us a message; at 10,000 vessels a sample is 10,000 state messages, 4 ms serial, four
//! fifths of the recording budget. Here a sample's messages are framed in parallel by the
//! recorder ([`frame_message`]), appended in the world's order, and each chunk's message
//! indexes, CRC and zstd frame are made on the rayon pool. The bytes depend only on the
//! messages, never on the threads. The layout is the MCAP spec's: magic, header, the data
//! section (schemas and channels as they are added, metadata, chunks each followed by its
//! message indexes), data end, the summary (schemas, channels, statistics, chunk indexes,
//! metadata indexes), the summary offsets, the footer, magic.

use std::collections::BTreeMap;
use std::fs::File;
use std::io::{Cursor, Write};

use binrw::BinWrite;
use mcap::records::{
    Channel, DataEnd, Footer, Header, Metadata, MetadataIndex, Statistics, SummaryOffset, op,
};

use super::chunk::{Piece, build_pieces, chunk_index};
use super::io::Io;

const MAGIC: &[u8] = b"\x89MCAP0\r\n";

/// Append a message record on `channel` at `time_ns` to `out`; `data` writes the message's
/// bytes. Choice: the sequence is 0, the spec's "not used" (the log times order the messages;
/// numbering them would need a pass over every record in file order).
pub fn frame_message(
    out: &mut Vec<u8>,
    channel: u16,
    time_ns: u64,
    data: impl FnOnce(&mut Vec<u8>),
) {
    let start = out.len();
    out.push(op::MESSAGE);
    out.extend_from_slice(&[0; 8]);
    out.extend_from_slice(&channel.to_le_bytes());
    out.extend_from_slice(&0u32.to_le_bytes());
    out.extend_from_slice(&time_ns.to_le_bytes());
    out.extend_from_slice(&time_ns.to_le_bytes());
    data(out);
    let len = (out.len() - start - 9) as u64;
    out[start + 1..start + 9].copy_from_slice(&len.to_le_bytes());
}

/// A record's body by binrw, with its opcode and length.
pub(super) fn record(opcode: u8, body: &impl for<'a> BinWrite<Args<'a> = ()>) -> Vec<u8> {
    let mut c = Cursor::new(Vec::with_capacity(64));
    c.write_all(&[opcode]).expect("in memory");
    c.write_all(&[0; 8]).expect("in memory");
    body.write_le(&mut c).expect("in memory");
    let mut v = c.into_inner();
    let len = (v.len() - 9) as u64;
    v[1..9].copy_from_slice(&len.to_le_bytes());
    v
}

pub(super) fn string(out: &mut Vec<u8>, s: &str) {
    out.extend_from_slice(&(s.len() as u32).to_le_bytes());
    out.extend_from_slice(s.as_bytes());
}

/// Message records laid end to end, with (channel, log time, offset) of each: `bytes`, then
/// each of `more` (a large message's parts, joined only when its chunk is built).
#[derive(Debug, Default)]
pub struct Segment {
    pub bytes: Vec<u8>,
    pub more: Vec<Vec<u8>>,
    pub messages: Vec<(u16, u64, u32)>,
}

impl Segment {
    pub fn len(&self) -> usize {
        self.bytes.len() + self.more.iter().map(Vec::len).sum::<usize>()
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

/// Messages waiting for their chunk, as segments: a sample's groups of vessels each come whole
/// (moved, not copied), the messages between them gather in an open segment. Chunks are cut
/// between segments.
#[derive(Debug, Default)]
struct Pending {
    segments: Vec<Segment>,
    /// The last segment takes single messages.
    open: bool,
    bytes: usize,
}

/// What waits to be written, in file order: records, or chunks still being compressed.
enum Out {
    /// A record (a metadata record names itself, for its index).
    Bytes(Vec<u8>, Option<String>),
    Chunks(std::sync::mpsc::Receiver<std::io::Result<Vec<Piece>>>),
}

/// The chunks being built, waiting for them. On a worker of a pool (the recorder runs its
/// samples on one), waiting means running the pool's other jobs, among them these chunks:
/// blocking there would deadlock a pool of one thread.
fn wait_for(
    rx: &std::sync::mpsc::Receiver<std::io::Result<Vec<Piece>>>,
) -> Option<std::io::Result<Vec<Piece>>> {
    use std::sync::mpsc::TryRecvError;
    loop {
        match rx.try_recv() {
            Ok(p) => return Some(p),
            Err(TryRecvError::Disconnected) => return None,
            Err(TryRecvError::Empty) => match rayon::yield_now() {
                Some(rayon::Yield::Executed) => {}
                Some(rayon::Yield::Idle) => std::thread::yield_now(),
                None => return rx.recv().ok(),
            },
        }
    }
}

/// An MCAP file being written.
pub struct McapFile {
    io: Io,
    pos: u64,
    schemas: Vec<Vec<u8>>,
    channels: Vec<Vec<u8>>,
    metadata_indexes: Vec<MetadataIndex>,
    /// Chunk index records ([`chunk_index`]), for the summary.
    chunk_indexes: Vec<Vec<u8>>,
    /// Messages per channel id.
    counts: Vec<u64>,
    span_ns: Option<(u64, u64)>,
    pending: Pending,
    queue: std::collections::VecDeque<Out>,
    chunk_bytes: usize,
    level: i32,
}

impl McapFile {
    /// Start a file: the magic and the header record.
    pub fn create(
        file: File,
        library: &str,
        chunk_bytes: usize,
        level: i32,
    ) -> std::io::Result<McapFile> {
        let mut f = McapFile {
            io: Io::start(file)?,
            pos: 0,
            schemas: Vec::new(),
            channels: Vec::new(),
            metadata_indexes: Vec::new(),
            chunk_indexes: Vec::new(),
            counts: Vec::new(),
            span_ns: None,
            pending: Pending::default(),
            queue: Default::default(),
            chunk_bytes,
            level,
        };
        f.put(MAGIC.to_vec())?;
        let header = Header {
            profile: String::new(),
            library: library.to_string(),
        };
        f.put(record(op::HEADER, &header))?;
        Ok(f)
    }

    /// Write bytes of the file.
    fn put(&mut self, b: Vec<u8>) -> std::io::Result<()> {
        self.pos += b.len() as u64;
        self.io.send(b)
    }

    pub fn add_schema(
        &mut self,
        id: u16,
        name: &str,
        encoding: &str,
        data: &[u8],
    ) -> std::io::Result<()> {
        let mut r = vec![op::SCHEMA];
        r.extend_from_slice(&[0; 8]);
        r.extend_from_slice(&id.to_le_bytes());
        string(&mut r, name);
        string(&mut r, encoding);
        r.extend_from_slice(&(data.len() as u32).to_le_bytes());
        r.extend_from_slice(data);
        let len = (r.len() - 9) as u64;
        r[1..9].copy_from_slice(&len.to_le_bytes());
        self.schemas.push(r.clone());
        self.put_in_order(r, None)?;
        Ok(())
    }

    pub fn add_channel(&mut self, id: u16, schema_id: u16, topic: &str) -> std::io::Result<()> {
        let r = record(
            op::CHANNEL,
            &Channel {
                id,
                schema_id,
                topic: topic.to_string(),
                message_encoding: "protobuf".to_string(),
                metadata: BTreeMap::new(),
            },
        );
        self.channels.push(r.clone());
        self.put_in_order(r, None)?;
        if self.counts.len() <= id as usize {
            self.counts.resize(id as usize + 1, 0);
        }
        Ok(())
    }

    pub fn write_metadata(&mut self, m: &Metadata) -> std::io::Result<()> {
        let r = record(op::METADATA, m);
        self.put_in_order(r, Some(m.name.clone()))
    }

    fn count(&mut self, messages: &[(u16, u64, u32)]) {
        for &(ch, t, _) in messages {
            self.counts[ch as usize] += 1;
            self.span_ns = Some(match self.span_ns {
                Some((a, b)) => (a.min(t), b.max(t)),
                None => (t, t),
            });
        }
    }

    /// Add a segment of framed message records ([`frame_message`]) whole, after what is
    /// pending.
    pub fn push_segment(&mut self, segment: Segment) {
        if segment.messages.is_empty() {
            return;
        }
        self.count(&segment.messages);
        self.pending.bytes += segment.len();
        self.pending.segments.push(segment);
        self.pending.open = false;
    }

    /// Add a message on `channel` at `time_ns`.
    pub fn push(&mut self, channel: u16, time_ns: u64, data: &[u8]) {
        self.push_with(channel, time_ns, |o| o.extend_from_slice(data));
    }

    /// Add a message on `channel` at `time_ns` whose bytes `data` writes in place.
    pub fn push_with(&mut self, channel: u16, time_ns: u64, data: impl FnOnce(&mut Vec<u8>)) {
        let p = &mut self.pending;
        if !p.open {
            p.segments.push(Segment::default());
            p.open = true;
        }
        let seg = p.segments.last_mut().expect("an open segment");
        let at = seg.bytes.len();
        frame_message(&mut seg.bytes, channel, time_ns, data);
        let entry = (channel, time_ns, at as u32);
        seg.messages.push(entry);
        p.bytes += seg.bytes.len() - at;
        self.count(&[entry]);
    }

    /// Cut the chunks that are full (all that is pending with `all`) and build them on the
    /// rayon pool in the background (their segments laid end to end, indexed, compressed);
    /// write what has finished, in order.
    pub fn cut(&mut self, all: bool) -> std::io::Result<()> {
        let p = &mut self.pending;
        if p.bytes >= self.chunk_bytes || (all && p.bytes > 0) {
            // Chunks of whole segments, each the first run past the chunk size; the rest
            // waits (unless `all`).
            let mut chunks: Vec<Vec<Segment>> = Vec::new();
            let (mut current, mut size) = (Vec::new(), 0);
            for seg in std::mem::take(&mut p.segments) {
                size += seg.len();
                current.push(seg);
                if size >= self.chunk_bytes {
                    chunks.push(std::mem::take(&mut current));
                    size = 0;
                }
            }
            if all && !current.is_empty() {
                chunks.push(std::mem::take(&mut current));
                size = 0;
            }
            // The open segment is the last: still open if it waits.
            p.open = p.open && !current.is_empty();
            p.segments = current;
            p.bytes = size;
            let level = self.level;
            let (tx, rx) = std::sync::mpsc::sync_channel(1);
            rayon::spawn(move || {
                let _ = tx.send(build_pieces(chunks, level));
            });
            self.queue.push_back(Out::Chunks(rx));
        }
        self.drain(false)
    }

    /// Wait for the chunks being compressed, and write them.
    pub fn settle(&mut self) -> std::io::Result<()> {
        self.drain(true)
    }

    /// Queue bytes of the data section after what is waiting to be written.
    fn put_in_order(&mut self, bytes: Vec<u8>, metadata: Option<String>) -> std::io::Result<()> {
        if self.queue.is_empty() {
            if let Some(name) = metadata {
                self.metadata_indexes.push(MetadataIndex {
                    offset: self.pos,
                    length: bytes.len() as u64,
                    name,
                });
            }
            return self.put(bytes);
        }
        self.queue.push_back(Out::Bytes(bytes, metadata));
        Ok(())
    }

    /// Write the queue's front while it is ready (all of it, waiting, with `wait`).
    fn drain(&mut self, wait: bool) -> std::io::Result<()> {
        while let Some(front) = self.queue.pop_front() {
            match front {
                Out::Bytes(b, metadata) => {
                    if let Some(name) = metadata {
                        self.metadata_indexes.push(MetadataIndex {
                            offset: self.pos,
                            length: b.len() as u64,
                            name,
                        });
                    }
                    self.put(b)?;
                }
                Out::Chunks(rx) => {
                    let pieces = if wait {
                        wait_for(&rx)
                    } else {
                        match rx.try_recv() {
                            Ok(p) => Some(p),
                            Err(std::sync::mpsc::TryRecvError::Empty) => {
                                self.queue.push_front(Out::Chunks(rx));
                                return Ok(());
                            }
                            Err(std::sync::mpsc::TryRecvError::Disconnected) => None,
                        }
                    };
                    let pieces = pieces
                        .ok_or_else(|| std::io::Error::other("a chunk's compression failed"))??;
                    for piece in pieces {
                        self.write_piece(piece)?;
                    }
                }
            }
        }
        Ok(())
    }

    fn write_piece(&mut self, piece: Piece) -> std::io::Result<()> {
        self.chunk_indexes.push(chunk_index(&piece, self.pos));
        self.put(piece.chunk)?;
        self.put(piece.indexes)
    }

    /// The rest of the messages, the data end, the summary, its offsets and the footer; then
    /// the file is flushed and synced.
    pub fn finish(mut self) -> std::io::Result<()> {
        self.cut(true)?;
        self.drain(true)?;
        // Choice: no data-section CRC (0, the spec's "not computed"): each chunk has its own,
        // and a CRC over the whole section would be one more serial pass over every byte.
        self.put(record(
            op::DATA_END,
            &DataEnd {
                data_section_crc: 0,
            },
        ))?;
        let summary_start = self.pos;
        let mut groups: Vec<(u8, u64, u64)> = Vec::new();
        let mut group =
            |f: &mut McapFile, opcode: u8, records: Vec<Vec<u8>>| -> std::io::Result<()> {
                if records.is_empty() {
                    return Ok(());
                }
                let start = f.pos;
                for r in records {
                    f.put(r)?;
                }
                groups.push((opcode, start, f.pos - start));
                Ok(())
            };
        let schemas = std::mem::take(&mut self.schemas);
        let schema_count = schemas.len() as u16;
        group(&mut self, op::SCHEMA, schemas)?;
        let channels = std::mem::take(&mut self.channels);
        group(&mut self, op::CHANNEL, channels)?;
        let (start, end) = self.span_ns.unwrap_or((0, 0));
        let stats = Statistics {
            message_count: self.counts.iter().sum(),
            schema_count,
            channel_count: self.counts.len() as u32,
            attachment_count: 0,
            metadata_count: self.metadata_indexes.len() as u32,
            chunk_count: self.chunk_indexes.len() as u32,
            message_start_time: start,
            message_end_time: end,
            channel_message_counts: self
                .counts
                .iter()
                .enumerate()
                .filter(|(_, n)| **n > 0)
                .map(|(ch, n)| (ch as u16, *n))
                .collect(),
        };
        group(
            &mut self,
            op::STATISTICS,
            vec![record(op::STATISTICS, &stats)],
        )?;
        let chunk_records = std::mem::take(&mut self.chunk_indexes);
        group(&mut self, op::CHUNK_INDEX, chunk_records)?;
        let metas = std::mem::take(&mut self.metadata_indexes);
        let meta_records = metas
            .iter()
            .map(|m| record(op::METADATA_INDEX, m))
            .collect();
        group(&mut self, op::METADATA_INDEX, meta_records)?;
        let offsets_start = self.pos;
        for (opcode, start, length) in groups {
            let so = SummaryOffset {
                group_opcode: opcode,
                group_start: start,
                group_length: length,
            };
            self.put(record(op::SUMMARY_OFFSET, &so))?;
        }
        let footer = Footer {
            summary_start,
            summary_offset_start: offsets_start,
            summary_crc: 0,
        };
        self.put(record(op::FOOTER, &footer))?;
        self.put(MAGIC.to_vec())?;
        self.io.stop()
    }
}

#[cfg(test)]
#[path = "file_tests.rs"]
mod tests;
