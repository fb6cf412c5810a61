//! A column table, written to Parquet (for DuckDB, Polars, pandas) and CSV, and read back
//! from Parquet (README "Monte Carlo encounter studies").
//!
//! Parquet through the `parquet` crate's column writers (no Arrow): every column required
//! (NaN stands for "not applicable" in a float column), snappy pages, a row group per
//! [`ROW_GROUP_ROWS`] rows, and key-value metadata. The bytes depend only on the table and
//! the metadata: no time stamps, and the same row groups for the same rows, so that a study
//! merged from shards is the file a single run writes.

use std::fs::File;
use std::path::Path;
use std::sync::Arc;

use parquet::basic::Compression;
use parquet::column::reader::ColumnReader;
use parquet::data_type::{BoolType, ByteArray, ByteArrayType, DoubleType, Int64Type};
use parquet::file::metadata::KeyValue;
use parquet::file::properties::WriterProperties;
use parquet::file::reader::FileReader;
use parquet::file::serialized_reader::SerializedFileReader;
use parquet::file::writer::SerializedFileWriter;
use parquet::schema::parser::parse_message_type;

use crate::error::Error;
use crate::record::csv::write_atomic;

/// Rows per row group.
pub const ROW_GROUP_ROWS: usize = 1 << 16;

/// One column's values.
#[derive(Debug, Clone, PartialEq)]
pub enum Column {
    F64(Vec<f64>),
    I64(Vec<i64>),
    Bool(Vec<bool>),
    Str(Vec<String>),
}

impl Column {
    pub fn len(&self) -> usize {
        match self {
            Column::F64(v) => v.len(),
            Column::I64(v) => v.len(),
            Column::Bool(v) => v.len(),
            Column::Str(v) => v.len(),
        }
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    fn parquet_type(&self) -> &'static str {
        match self {
            Column::F64(_) => "double",
            Column::I64(_) => "int64",
            Column::Bool(_) => "boolean",
            Column::Str(_) => "binary",
        }
    }

    fn empty_like(&self) -> Column {
        match self {
            Column::F64(_) => Column::F64(Vec::new()),
            Column::I64(_) => Column::I64(Vec::new()),
            Column::Bool(_) => Column::Bool(Vec::new()),
            Column::Str(_) => Column::Str(Vec::new()),
        }
    }

    /// Append `other`'s values (of the same type).
    fn extend(&mut self, other: &Column) -> bool {
        match (self, other) {
            (Column::F64(a), Column::F64(b)) => a.extend_from_slice(b),
            (Column::I64(a), Column::I64(b)) => a.extend_from_slice(b),
            (Column::Bool(a), Column::Bool(b)) => a.extend_from_slice(b),
            (Column::Str(a), Column::Str(b)) => a.extend_from_slice(b),
            _ => return false,
        }
        true
    }

    /// Value `i` as a CSV field.
    fn csv_field(&self, i: usize, out: &mut String) {
        use std::fmt::Write;
        match self {
            Column::F64(v) => {
                let _ = write!(out, "{}", v[i]);
            }
            Column::I64(v) => {
                let _ = write!(out, "{}", v[i]);
            }
            Column::Bool(v) => out.push_str(if v[i] { "true" } else { "false" }),
            Column::Str(v) => {
                let s = &v[i];
                if s.contains([',', '"', '\n', '\r']) {
                    out.push('"');
                    out.push_str(&s.replace('"', "\"\""));
                    out.push('"');
                } else {
                    out.push_str(s);
                }
            }
        }
    }
}

/// Named columns of equal length.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Table {
    pub columns: Vec<(String, Column)>,
}

impl Table {
    pub fn rows(&self) -> usize {
        self.columns.first().map_or(0, |(_, c)| c.len())
    }

    pub fn column(&self, name: &str) -> Option<&Column> {
        self.columns.iter().find(|(n, _)| n == name).map(|(_, c)| c)
    }

    pub fn f64s(&self, name: &str) -> Option<&[f64]> {
        match self.column(name)? {
            Column::F64(v) => Some(v),
            _ => None,
        }
    }

    pub fn i64s(&self, name: &str) -> Option<&[i64]> {
        match self.column(name)? {
            Column::I64(v) => Some(v),
            _ => None,
        }
    }

    pub fn bools(&self, name: &str) -> Option<&[bool]> {
        match self.column(name)? {
            Column::Bool(v) => Some(v),
            _ => None,
        }
    }

    pub fn strs(&self, name: &str) -> Option<&[String]> {
        match self.column(name)? {
            Column::Str(v) => Some(v),
            _ => None,
        }
    }

    /// The tables one after the other; they must have the same columns, in the same order
    /// and of the same types.
    pub fn concat(tables: &[Table]) -> Result<Table, String> {
        let Some(first) = tables.first() else {
            return Ok(Table::default());
        };
        let mut out = Table {
            columns: first
                .columns
                .iter()
                .map(|(n, c)| (n.clone(), c.empty_like()))
                .collect(),
        };
        for (k, t) in tables.iter().enumerate() {
            let same = t.columns.len() == out.columns.len()
                && t.columns
                    .iter()
                    .zip(&out.columns)
                    .all(|((a, _), (b, _))| a == b);
            if !same {
                return Err(format!("table {k} has other columns than the first"));
            }
            for ((_, dst), (name, src)) in out.columns.iter_mut().zip(&t.columns) {
                if !dst.extend(src) {
                    return Err(format!("column {name} of table {k} has another type"));
                }
            }
        }
        Ok(out)
    }

    /// The table as CSV: a header of the column names, a line a row.
    pub fn to_csv(&self) -> String {
        let mut s = self
            .columns
            .iter()
            .map(|(n, _)| n.as_str())
            .collect::<Vec<_>>()
            .join(",");
        s.push('\n');
        for i in 0..self.rows() {
            for (k, (_, c)) in self.columns.iter().enumerate() {
                if k > 0 {
                    s.push(',');
                }
                c.csv_field(i, &mut s);
            }
            s.push('\n');
        }
        s
    }

    /// The table as a Parquet file's bytes, with `metadata` as its key-value metadata.
    pub fn to_parquet(&self, metadata: &[(&str, &str)]) -> parquet::errors::Result<Vec<u8>> {
        let fields: Vec<String> = self
            .columns
            .iter()
            .map(|(n, c)| {
                let utf8 = if matches!(c, Column::Str(_)) {
                    " (UTF8)"
                } else {
                    ""
                };
                format!("required {} {n}{utf8};", c.parquet_type())
            })
            .collect();
        let schema = Arc::new(parse_message_type(&format!(
            "message runs {{ {} }}",
            fields.join(" ")
        ))?);
        let props = WriterProperties::builder()
            .set_compression(Compression::SNAPPY)
            .set_created_by(format!("narrows {}", env!("CARGO_PKG_VERSION")))
            .set_key_value_metadata(Some(
                metadata
                    .iter()
                    .map(|(k, v)| KeyValue::new(k.to_string(), v.to_string()))
                    .collect(),
            ))
            .build();
        let mut w = SerializedFileWriter::new(Vec::new(), schema, Arc::new(props))?;
        let n = self.rows();
        let mut start = 0;
        // An empty table is one empty row group, so that its schema can be read back.
        while start < n || (n == 0 && start == 0) {
            let end = (start + ROW_GROUP_ROWS).min(n);
            let mut rg = w.next_row_group()?;
            for (_, c) in &self.columns {
                let Some(mut col) = rg.next_column()? else {
                    break;
                };
                match c {
                    Column::F64(v) => {
                        col.typed::<DoubleType>()
                            .write_batch(&v[start..end], None, None)?;
                    }
                    Column::I64(v) => {
                        col.typed::<Int64Type>()
                            .write_batch(&v[start..end], None, None)?;
                    }
                    Column::Bool(v) => {
                        col.typed::<BoolType>()
                            .write_batch(&v[start..end], None, None)?;
                    }
                    Column::Str(v) => {
                        let b: Vec<ByteArray> = v[start..end]
                            .iter()
                            .map(|s| ByteArray::from(s.as_str()))
                            .collect();
                        col.typed::<ByteArrayType>().write_batch(&b, None, None)?;
                    }
                }
                col.close()?;
            }
            rg.close()?;
            if n == 0 {
                break;
            }
            start = end;
        }
        w.into_inner()
    }

    /// Write the table to `path` as Parquet, through a temporary file renamed into place.
    pub fn write_parquet(&self, path: &Path, metadata: &[(&str, &str)]) -> Result<(), Error> {
        let bytes = self.to_parquet(metadata).map_err(|e| {
            Error::io(
                format!("encoding {}", path.display()),
                std::io::Error::other(e.to_string()),
            )
        })?;
        write_atomic(path, &bytes)
    }

    /// The key-value metadata of a Parquet file, without its rows.
    pub fn read_parquet_metadata(path: &Path) -> Result<Vec<(String, String)>, String> {
        let file = File::open(path).map_err(|e| format!("cannot be read: {e}"))?;
        let reader = SerializedFileReader::new(file).map_err(|e| format!("is not Parquet: {e}"))?;
        Ok(key_values(&reader))
    }

    /// The names and types of the columns, in order.
    pub fn schema(&self) -> Vec<(&str, &'static str)> {
        self.columns
            .iter()
            .map(|(n, c)| (n.as_str(), c.parquet_type()))
            .collect()
    }

    /// Read a Parquet file of required columns (as this module writes them), with its
    /// key-value metadata.
    pub fn read_parquet(path: &Path) -> Result<(Table, Vec<(String, String)>), String> {
        let file = File::open(path).map_err(|e| format!("cannot be read: {e}"))?;
        let reader = SerializedFileReader::new(file).map_err(|e| format!("is not Parquet: {e}"))?;
        let meta = reader.metadata();
        let kv = key_values(&reader);
        let schema = meta.file_metadata().schema_descr();
        let mut columns: Vec<(String, Column)> = Vec::with_capacity(schema.num_columns());
        for c in schema.columns() {
            use parquet::basic::Type;
            if c.max_def_level() != 0 || c.max_rep_level() != 0 {
                return Err(format!(
                    "column {} is optional or repeated, not a column narrows writes",
                    c.name()
                ));
            }
            let col = match c.physical_type() {
                Type::DOUBLE => Column::F64(Vec::new()),
                Type::INT64 => Column::I64(Vec::new()),
                Type::BOOLEAN => Column::Bool(Vec::new()),
                Type::BYTE_ARRAY => Column::Str(Vec::new()),
                t => {
                    return Err(format!(
                        "column {} is of type {t}, not one narrows writes",
                        c.name()
                    ));
                }
            };
            columns.push((c.name().to_string(), col));
        }
        let bad = |e: parquet::errors::ParquetError| format!("cannot be decoded: {e}");
        for g in 0..reader.num_row_groups() {
            let rg = reader.get_row_group(g).map_err(bad)?;
            let rows = rg.metadata().num_rows() as usize;
            for (j, (name, col)) in columns.iter_mut().enumerate() {
                let reader = rg.get_column_reader(j).map_err(bad)?;
                let read = match (reader, col) {
                    (ColumnReader::DoubleColumnReader(mut r), Column::F64(v)) => {
                        r.read_records(rows, None, None, v).map_err(bad)?.0
                    }
                    (ColumnReader::Int64ColumnReader(mut r), Column::I64(v)) => {
                        r.read_records(rows, None, None, v).map_err(bad)?.0
                    }
                    (ColumnReader::BoolColumnReader(mut r), Column::Bool(v)) => {
                        r.read_records(rows, None, None, v).map_err(bad)?.0
                    }
                    (ColumnReader::ByteArrayColumnReader(mut r), Column::Str(v)) => {
                        let mut b: Vec<ByteArray> = Vec::with_capacity(rows);
                        let n = r.read_records(rows, None, None, &mut b).map_err(bad)?.0;
                        for x in b {
                            v.push(
                                x.as_utf8()
                                    .map_err(|e| format!("column {name} is not UTF-8: {e}"))?
                                    .to_string(),
                            );
                        }
                        n
                    }
                    _ => return Err(format!("column {name} changed type between row groups")),
                };
                if read != rows {
                    return Err(format!(
                        "column {name} of row group {g} holds {read} of its {rows} rows"
                    ));
                }
            }
        }
        Ok((Table { columns }, kv))
    }
}

/// A Parquet file's key-value metadata.
fn key_values(reader: &SerializedFileReader<File>) -> Vec<(String, String)> {
    reader
        .metadata()
        .file_metadata()
        .key_value_metadata()
        .map(|kv| {
            kv.iter()
                .map(|e| (e.key.clone(), e.value.clone().unwrap_or_default()))
                .collect()
        })
        .unwrap_or_default()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn table(n: usize) -> Table {
        Table {
            columns: vec![
                ("run".into(), Column::I64((0..n as i64).collect())),
                (
                    "x_m".into(),
                    Column::F64((0..n).map(|i| i as f64 * 0.25 - 1.0).collect()),
                ),
                (
                    "hit".into(),
                    Column::Bool((0..n).map(|i| i % 3 == 0).collect()),
                ),
                (
                    "why".into(),
                    Column::Str((0..n).map(|i| format!("r{i}, \"q\"")).collect()),
                ),
            ],
        }
    }

    #[test]
    fn parquet_round_trips_over_row_groups() {
        let dir = tempfile::tempdir().unwrap();
        let t = table(ROW_GROUP_ROWS + 5);
        let p = dir.path().join("t.parquet");
        t.write_parquet(&p, &[("k", "v")]).unwrap();
        let (back, kv) = Table::read_parquet(&p).unwrap();
        assert_eq!(back, t);
        assert!(kv.contains(&("k".to_string(), "v".to_string())));
        // The same table gives the same bytes.
        assert_eq!(
            t.to_parquet(&[("k", "v")]).unwrap(),
            std::fs::read(&p).unwrap()
        );
    }

    #[test]
    fn concat_is_the_rows_in_order_and_refuses_other_columns() {
        let (a, b) = (table(3), table(2));
        let c = Table::concat(&[a.clone(), b]).unwrap();
        assert_eq!(c.i64s("run").unwrap(), &[0, 1, 2, 0, 1]);
        let mut other = a.clone();
        other.columns.pop();
        assert!(Table::concat(&[a, other]).is_err());
    }

    #[test]
    fn csv_quotes_what_needs_quoting() {
        let s = table(1).to_csv();
        assert_eq!(s, "run,x_m,hit,why\n0,-1,true,\"r0, \"\"q\"\"\"\n");
    }
}
