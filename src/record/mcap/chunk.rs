//! One chunk of the run log, built from message records laid end to end: the records
//! streamed through zstd, their CRC, one message index per channel, and the chunk index that
//! the summary will hold (MCAP spec: Chunk, Message Index, Chunk Index records).

use mcap::records::{ChunkHeader, op};
use rayon::prelude::*;

use super::file::{Segment, record, string};

/// A compressed chunk and its message indexes, ready to be written.
pub struct Piece {
    pub chunk: Vec<u8>,
    /// The message index records, laid end to end.
    pub indexes: Vec<u8>,
    /// The chunk index's `message_index_offsets` map as it is written (u16 channel, u64
    /// offset), the offsets from the start of `indexes` until the piece is placed.
    pub index_map: Vec<u8>,
    pub start_ns: u64,
    pub end_ns: u64,
    pub compressed: u64,
    pub uncompressed: u64,
}

/// A chunk index record ([`mcap::records::ChunkIndex`]'s layout, checked against the crate's: test) of a
/// chunk written at `chunk_start`, its message indexes right after it: the map's offsets are
/// moved from the piece's own to the file's. Written by hand, in place of the crate's
/// `BTreeMap`, because a chunk of a sample of 10,000 vessels indexes 3,000 channels; made
/// when the chunk is written, so that the file keeps each chunk's index as bytes until the
/// summary.
pub fn chunk_index(p: &Piece, chunk_start: u64) -> Vec<u8> {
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
pub fn message_index(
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
pub fn make_piece(segments: &[Segment], level: i32) -> std::io::Result<Piece> {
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

/// Index and compress each chunk's segments, the chunks in parallel.
pub fn build_pieces(chunks: Vec<Vec<Segment>>, level: i32) -> std::io::Result<Vec<Piece>> {
    chunks
        .into_par_iter()
        .map(|segments| make_piece(&segments, level))
        .collect()
}
