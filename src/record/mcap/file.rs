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
    Channel, ChunkHeader, DataEnd, Footer, Header, Metadata, MetadataIndex, Statistics,
    SummaryOffset, op,
};
use rayon::prelude::*;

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
fn record(opcode: u8, body: &impl for<'a> BinWrite<Args<'a> = ()>) -> Vec<u8> {
    let mut c = Cursor::new(Vec::with_capacity(64));
    c.write_all(&[opcode]).expect("in memory");
    c.write_all(&[0; 8]).expect("in memory");
    body.write_le(&mut c).expect("in memory");
    let mut v = c.into_inner();
    let len = (v.len() - 9) as u64;
    v[1..9].copy_from_slice(&len.to_le_bytes());
    v
}

fn string(out: &mut Vec<u8>, s: &str) {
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

/// A compressed chunk and its message indexes, ready to be written.
struct Piece {
    chunk: Vec<u8>,
    /// The message index records, laid end to end.
    indexes: Vec<u8>,
    /// The chunk index's `message_index_offsets` map as it is written (u16 channel, u64
    /// offset), the offsets from the start of `indexes` until the piece is placed.
    index_map: Vec<u8>,
    start_ns: u64,
    end_ns: u64,
    compressed: u64,
    uncompressed: u64,
}

/// A chunk index record ([`ChunkIndex`]'s layout, checked against the crate's: test) of a
/// chunk written at `chunk_start`, its message indexes right after it: the map's offsets are
/// moved from the piece's own to the file's. Written by hand, in place of the crate's
/// `BTreeMap`, because a chunk of a sample of 10,000 vessels indexes 3,000 channels; made
/// when the chunk is written, so that the file keeps each chunk's index as bytes until the
/// summary.
fn chunk_index(p: &Piece, chunk_start: u64) -> Vec<u8> {
    let index_start = chunk_start + p.chunk.len() as u64;
    let mut r = Vec::with_capacity(100 + p.index_map.len());
    r.push(op::CHUNK_INDEX);
    r.extend_from_slice(&[0; 8]);
    for v in [p.start_ns, p.end_ns, chunk_start, p.chunk.len() as u64] {
        r.extend_from_slice(&v.to_le_bytes());
    }
    r.extend_from_slice(&(p.index_map.len() as u32).to_le_bytes());
    for e in p.index_map.chunks_exact(10) {
        let off = u64::from_le_bytes(e[2..].try_into().expect("8 bytes"));
        r.extend_from_slice(&e[..2]);
        r.extend_from_slice(&(index_start + off).to_le_bytes());
    }
    r.extend_from_slice(&(p.indexes.len() as u64).to_le_bytes());
    string(&mut r, "zstd");
    r.extend_from_slice(&p.compressed.to_le_bytes());
    r.extend_from_slice(&p.uncompressed.to_le_bytes());
    let len = (r.len() - 9) as u64;
    r[1..9].copy_from_slice(&len.to_le_bytes());
    r
}

/// Append a message index record: the layout of `mcap::records::MessageIndex` (opcode, length,
/// channel, the entries' byte length, then (log time, offset) pairs), written by hand because a
/// sample of 10,000 vessels has 10,000 of them (checked against the crate's: test).
fn message_index(
    out: &mut Vec<u8>,
    channel: u16,
    entries: impl ExactSizeIterator<Item = (u64, u64)>,
) {
    let bytes = 16 * entries.len();
    out.push(op::MESSAGE_INDEX);
    out.extend_from_slice(&((2 + 4 + bytes) as u64).to_le_bytes());
    out.extend_from_slice(&channel.to_le_bytes());
    out.extend_from_slice(&(bytes as u32).to_le_bytes());
    for (t, off) in entries {
        out.extend_from_slice(&t.to_le_bytes());
        out.extend_from_slice(&off.to_le_bytes());
    }
}

thread_local! {
    /// Each thread's zstd context, kept from chunk to chunk (its tables are allocated once).
    static ZSTD: std::cell::RefCell<zstd::zstd_safe::CCtx<'static>> =
        std::cell::RefCell::new(zstd::zstd_safe::CCtx::create());
}

/// Append `parts` to `out` as one zstd frame at `level`, streamed part by part (the parts are
/// never joined: the chunk's records are read once, by the compressor). Returns the
/// compressed size.
fn compress_parts<'a>(
    out: &mut Vec<u8>,
    parts: impl Iterator<Item = &'a [u8]>,
    len: usize,
    level: i32,
) -> std::io::Result<usize> {
    use zstd::zstd_safe::{CParameter, InBuffer, OutBuffer, ResetDirective, zstd_sys};
    let fail =
        |e: usize| std::io::Error::other(format!("zstd: {}", zstd::zstd_safe::get_error_name(e)));
    ZSTD.with_borrow_mut(|z| {
        z.reset(ResetDirective::SessionOnly).map_err(fail)?;
        z.set_parameter(CParameter::CompressionLevel(level))
            .map_err(fail)?;
        z.set_pledged_src_size(Some(len as u64)).map_err(fail)?;
        let start = out.len();
        out.reserve(zstd::zstd_safe::compress_bound(len));
        let mut dst = OutBuffer::around_pos(out, start);
        for part in parts {
            let mut src = InBuffer::around(part);
            while src.pos() < part.len() {
                z.compress_stream2(
                    &mut dst,
                    &mut src,
                    zstd_sys::ZSTD_EndDirective::ZSTD_e_continue,
                )
                .map_err(fail)?;
            }
        }
        let mut none = InBuffer::around(&[]);
        while z
            .compress_stream2(&mut dst, &mut none, zstd_sys::ZSTD_EndDirective::ZSTD_e_end)
            .map_err(fail)?
            > 0
        {}
        let end = dst.pos();
        Ok(end - start)
    })
}

/// Make a chunk of `segments`, laid end to end: its records compressed, its CRC, and a message
/// index per channel with the chunk index's map of them.
fn make_piece(segments: &[Segment], level: i32) -> std::io::Result<Piece> {
    let parts = || {
        segments
            .iter()
            .flat_map(|s| std::iter::once(&s.bytes).chain(&s.more))
            .map(Vec::as_slice)
    };
    let len: usize = segments.iter().map(Segment::len).sum();
    let mut crc = crc32fast::Hasher::new();
    parts().for_each(|p| crc.update(p));
    // Each message with its offset in the chunk's records.
    let mut messages = Vec::with_capacity(segments.iter().map(|s| s.messages.len()).sum());
    let mut base = 0u32;
    for s in segments {
        messages.extend(s.messages.iter().map(|&(c, t, o)| (c, t, o + base)));
        base += s.len() as u32;
    }
    let (start_ns, end_ns) = messages
        .iter()
        .fold((u64::MAX, 0), |(a, b), m| (a.min(m.1), b.max(m.1)));
    // The header with the CRC and compressed size to come (patched in below).
    let header = ChunkHeader {
        message_start_time: start_ns,
        message_end_time: end_ns,
        uncompressed_size: len as u64,
        uncompressed_crc: 0,
        compression: "zstd".to_string(),
        compressed_size: 0,
    };
    let mut chunk = record(op::CHUNK, &header);
    let head = chunk.len();
    let compressed = compress_parts(&mut chunk, parts(), len, level)?;
    // The CRC follows the opcode, the length and three u64s; the compressed size ends the
    // header.
    chunk[33..37].copy_from_slice(&crc.finalize().to_le_bytes());
    chunk[head - 8..head].copy_from_slice(&(compressed as u64).to_le_bytes());
    let record_len = (chunk.len() - 9) as u64;
    chunk[1..9].copy_from_slice(&record_len.to_le_bytes());
    // One message index per channel, channels in id order, entries in file order.
    let mut order: Vec<usize> = (0..messages.len()).collect();
    order.sort_by_key(|&k| messages[k].0);
    let mut indexes = Vec::with_capacity(messages.len() * 40);
    let mut index_map = Vec::new();
    let mut k = 0;
    while k < order.len() {
        let ch = messages[order[k]].0;
        let n = order[k..]
            .iter()
            .take_while(|&&j| messages[j].0 == ch)
            .count();
        index_map.extend_from_slice(&ch.to_le_bytes());
        index_map.extend_from_slice(&(indexes.len() as u64).to_le_bytes());
        message_index(
            &mut indexes,
            ch,
            order[k..k + n].iter().map(|&j| {
                let (_, t, off) = messages[j];
                (t, u64::from(off))
            }),
        );
        k += n;
    }
    Ok(Piece {
        chunk,
        indexes,
        index_map,
        start_ns,
        end_ns,
        compressed: compressed as u64,
        uncompressed: len as u64,
    })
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

/// Index and compress each chunk's segments, the chunks in parallel.
fn build_pieces(chunks: Vec<Vec<Segment>>, level: i32) -> std::io::Result<Vec<Piece>> {
    chunks
        .into_par_iter()
        .map(|segments| make_piece(&segments, level))
        .collect()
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
