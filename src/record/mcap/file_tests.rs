//! Tests of the MCAP file writer against the `mcap` crate's own records and reader.
use super::*;
use crate::record::mcap::chunk::{make_piece, message_index};
use mcap::records::{MessageHeader, MessageIndex, MessageIndexEntry};

#[test]
fn hand_framed_records_are_the_crates() {
    // A message record: the crate's MessageHeader, then the data.
    let mut mine = Vec::new();
    frame_message(&mut mine, 7, 123_456_789, |o| o.extend_from_slice(b"abc"));
    let header = MessageHeader {
        channel_id: 7,
        sequence: 0,
        log_time: 123_456_789,
        publish_time: 123_456_789,
    };
    let mut theirs = record(op::MESSAGE, &header);
    theirs.extend_from_slice(b"abc");
    let len = (theirs.len() - 9) as u64;
    theirs[1..9].copy_from_slice(&len.to_le_bytes());
    assert_eq!(mine, theirs);
    // A message index.
    let mut mine = Vec::new();
    message_index(&mut mine, 3, [(10, 0), (20, 64)].into_iter());
    let theirs = record(
        op::MESSAGE_INDEX,
        &MessageIndex {
            channel_id: 3,
            records: vec![
                MessageIndexEntry {
                    log_time: 10,
                    offset: 0,
                },
                MessageIndexEntry {
                    log_time: 20,
                    offset: 64,
                },
            ],
        },
    );
    assert_eq!(mine, theirs);
}

#[test]
fn a_file_reads_back_with_the_crates_reader_whatever_the_chunking() {
    let dir = tempfile::tempdir().unwrap();
    for chunk in [64usize, 1 << 20] {
        let path = dir.path().join(format!("t{chunk}.mcap"));
        let mut f = McapFile::create(File::create(&path).unwrap(), "test", chunk, 1).unwrap();
        f.add_schema(1, "s", "protobuf", b"schema").unwrap();
        for ch in 0..3 {
            f.add_channel(ch, 1, &format!("/t{ch}")).unwrap();
        }
        let mut sent = Vec::new();
        for k in 0..50u64 {
            let data = format!("message {k}").into_bytes();
            let ch = (k % 3) as u16;
            if k % 2 == 0 {
                f.push(ch, 1000 + k, &data);
            } else {
                // A message in two parts, as /tf is written.
                let mut seg = Segment::default();
                frame_message(&mut seg.bytes, ch, 1000 + k, |o| {
                    o.extend_from_slice(&data[..3])
                });
                let len = u64::from_le_bytes(seg.bytes[1..9].try_into().unwrap())
                    + (data.len() - 3) as u64;
                seg.bytes[1..9].copy_from_slice(&len.to_le_bytes());
                seg.more.push(data[3..].to_vec());
                seg.messages.push((ch, 1000 + k, 0));
                f.push_segment(seg);
            }
            sent.push((ch, 1000 + k, data));
            f.cut(false).unwrap();
        }
        f.finish().unwrap();
        let bytes = std::fs::read(&path).unwrap();
        let got: Vec<_> = mcap::MessageStream::new(&bytes)
            .unwrap()
            .map(|m| {
                let m = m.unwrap();
                (m.channel.id, m.log_time, m.data.into_owned())
            })
            .collect();
        assert_eq!(got, sent, "chunk {chunk}");
        let summary = mcap::Summary::read(&bytes).unwrap().unwrap();
        let stats = summary.stats.clone().unwrap();
        assert_eq!(stats.message_count, 50);
        assert_eq!(stats.channel_message_counts[&0], 17);
        assert_eq!(summary.channels.len(), 3);
        // Chunk by chunk through the indexes, as a seeking reader does.
        let mut indexed = 0;
        for c in &summary.chunk_indexes {
            indexed += summary.stream_chunk(&bytes, c).unwrap().count();
        }
        assert_eq!(indexed, 50);
        if chunk == 64 {
            assert!(summary.chunk_indexes.len() > 5, "small chunks are cut");
        }
    }
}

#[test]
fn hand_written_chunk_indexes_are_the_crates() {
    // A chunk of two segments on channels 2 and 5, placed at byte 1,000 of a file.
    let mut a = Segment::default();
    frame_message(&mut a.bytes, 5, 10, |o| o.extend_from_slice(b"first"));
    a.messages.push((5, 10, 0));
    let mut b = Segment::default();
    frame_message(&mut b.bytes, 2, 20, |o| o.extend_from_slice(b"second"));
    b.messages.push((2, 20, 0));
    let at = b.bytes.len() as u32;
    frame_message(&mut b.bytes, 5, 30, |o| o.extend_from_slice(b"third"));
    b.messages.push((5, 30, at));
    let piece = make_piece(&[a, b], 1).unwrap();
    let mine = chunk_index(&piece, 1_000);
    let index_start = 1_000 + piece.chunk.len() as u64;
    // Channel 2's index comes first (channels in id order), then channel 5's.
    let channel_2_index_len = 1 + 8 + 2 + 4 + 16;
    let theirs = record(
        op::CHUNK_INDEX,
        &mcap::records::ChunkIndex {
            message_start_time: 10,
            message_end_time: 30,
            chunk_start_offset: 1_000,
            chunk_length: piece.chunk.len() as u64,
            message_index_offsets: BTreeMap::from([
                (2, index_start),
                (5, index_start + channel_2_index_len),
            ]),
            message_index_length: piece.indexes.len() as u64,
            compression: "zstd".into(),
            compressed_size: piece.compressed,
            uncompressed_size: piece.uncompressed,
        },
    );
    assert_eq!(mine, theirs);
    // The chunk's records, decompressed, are the segments end to end, and its CRC is theirs.
    assert_eq!(piece.chunk[0], op::CHUNK);
    let len = u64::from_le_bytes(piece.chunk[1..9].try_into().unwrap()) as usize;
    assert_eq!(len + 9, piece.chunk.len());
    let record = mcap::read::parse_record(op::CHUNK, &piece.chunk[9..]).unwrap();
    let mcap::records::Record::Chunk { header, data } = record else {
        panic!("a chunk record");
    };
    let plain = zstd::bulk::decompress(&data, header.uncompressed_size as usize).unwrap();
    assert_eq!(plain.len() as u64, piece.uncompressed);
    assert_eq!(header.uncompressed_crc, crc32fast::hash(&plain));
    assert!(plain.windows(5).any(|w| w == b"first"));
    assert!(plain.ends_with(b"third"));
}
