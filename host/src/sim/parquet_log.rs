//! The time-series log as Parquet ([`ParquetLog`]): the CSV log's columns and rows, written a
//! row group at a time, in parts of bounded size so that memory does not grow with the
//! flight.

use std::fs::File;
use std::path::Path;

use super::output::{log_columns, log_row, Cell};
use super::run::CycleRecord;

/// The time-series log as Parquet, for long runs: the same columns as the CSV, every one a
/// DOUBLE (states as their codes: FDD 0 healthy, 1 detected, 2 isolated, 3 identified,
/// 4 cleared; stage 0 nominal, 1 excluded, 2 compensated, 3 awaiting_normal, 4 readmitting;
/// lateral mode 0 rate command, 1 heading hold; a missing value is NaN). Rows are buffered and
/// written a row group at a time ([`ROW_GROUP`] rows, 12 MB of buffer). The format's footer
/// is what one file cannot bound: the writer keeps every row group's metadata until it writes
/// the footer at the end, about 170 kB a row group of this log's 250 columns. So a file holds
/// at most [`GROUPS_PER_FILE`] row groups (600,000 rows: 25 minutes of flight at 400 Hz, 100
/// at 100 Hz) and the log goes on in the next part, `log.parquet`, `log-2.parquet`,
/// `log-3.parquet`, ..., each a whole Parquet file with the same schema (read them together
/// as one data set, e.g. `pyarrow.dataset.dataset(glob)` or polars' `scan_parquet("log*.parquet")`);
/// memory stays under 12 MB of rows and 17 MB of metadata whatever the flight's length.
pub struct ParquetLog {
    writer: parquet::file::writer::SerializedFileWriter<File>,
    columns: Vec<Vec<f64>>,
    cells: Vec<Cell>,
    first_path: std::path::PathBuf,
    schema: std::sync::Arc<parquet::schema::types::Type>,
    properties: std::sync::Arc<parquet::file::properties::WriterProperties>,
    part: u32,
    groups_in_part: usize,
    rows_per_group: usize,
    groups_per_file: usize,
}

impl std::fmt::Debug for ParquetLog {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("ParquetLog")
    }
}

/// Rows in one Parquet row group (a minute of flight at 100 Hz).
const ROW_GROUP: usize = 6000;

/// Row groups in one file of the log before it goes on in the next part.
pub const GROUPS_PER_FILE: usize = 100;

/// Part `part` (1 the first) of the log whose first file is `first`: `log.parquet`,
/// `log-2.parquet`, ...
pub fn parquet_part_path(first: &Path, part: u32) -> std::path::PathBuf {
    if part <= 1 {
        return first.to_path_buf();
    }
    let stem = first.file_stem().and_then(|s| s.to_str()).unwrap_or("log");
    first.with_file_name(format!("{stem}-{part}.parquet"))
}

fn parquet_error(e: parquet::errors::ParquetError) -> std::io::Error {
    std::io::Error::other(e)
}

impl ParquetLog {
    /// Creates `path`.
    pub fn create(path: &Path) -> std::io::Result<ParquetLog> {
        use parquet::basic::{Repetition, Type as PhysicalType};
        use parquet::schema::types::Type;
        use std::sync::Arc;
        let names = log_columns();
        let mut fields = Vec::with_capacity(names.len());
        for name in &names {
            fields.push(Arc::new(
                Type::primitive_type_builder(name, PhysicalType::DOUBLE)
                    .with_repetition(Repetition::REQUIRED)
                    .build()
                    .map_err(parquet_error)?,
            ));
        }
        let schema = Arc::new(
            Type::group_type_builder("cycle")
                .with_fields(fields)
                .build()
                .map_err(parquet_error)?,
        );
        // The writer keeps every row group's metadata in memory until the footer. Page
        // statistics (a column index) and offset indexes would add to it for every row group;
        // a row group's own statistics (each column's min and max) stay.
        let properties = Arc::new(
            parquet::file::properties::WriterProperties::builder()
                .set_statistics_enabled(parquet::file::properties::EnabledStatistics::Chunk)
                .set_offset_index_disabled(true)
                .build(),
        );
        let writer = parquet::file::writer::SerializedFileWriter::new(
            ftc_scenario::output::create(path)?,
            Arc::clone(&schema),
            Arc::clone(&properties),
        )
        .map_err(parquet_error)?;
        Ok(ParquetLog {
            writer,
            columns: vec![Vec::with_capacity(ROW_GROUP); names.len()],
            cells: Vec::with_capacity(names.len()),
            first_path: path.to_path_buf(),
            schema,
            properties,
            part: 1,
            groups_in_part: 0,
            rows_per_group: ROW_GROUP,
            groups_per_file: GROUPS_PER_FILE,
        })
    }

    /// The same log with `rows` rows a row group and `groups` row groups a file (each at
    /// least 1), so that a test sees parts without flying hours.
    #[cfg(test)]
    fn with_parts(mut self, rows: usize, groups: usize) -> ParquetLog {
        self.rows_per_group = rows.max(1);
        self.groups_per_file = groups.max(1);
        self
    }

    /// Closes the full part and opens the next: its footer written, its metadata freed.
    fn next_part(&mut self) -> std::io::Result<()> {
        let path = parquet_part_path(&self.first_path, self.part.saturating_add(1));
        let writer = parquet::file::writer::SerializedFileWriter::new(
            ftc_scenario::output::create(&path)?,
            std::sync::Arc::clone(&self.schema),
            std::sync::Arc::clone(&self.properties),
        )
        .map_err(parquet_error)?;
        std::mem::replace(&mut self.writer, writer)
            .close()
            .map_err(parquet_error)?;
        self.part = self.part.saturating_add(1);
        self.groups_in_part = 0;
        Ok(())
    }

    /// Appends one cycle.
    pub fn write(&mut self, record: &CycleRecord) -> std::io::Result<()> {
        log_row(record, &mut self.cells);
        for (column, cell) in self.columns.iter_mut().zip(&self.cells) {
            column.push(match cell {
                Cell::Num(v) => *v,
                Cell::Code(code, _) => f64::from(*code),
                Cell::Missing => f64::NAN,
            });
        }
        if self
            .columns
            .first()
            .is_some_and(|c| c.len() >= self.rows_per_group)
        {
            self.write_group()?;
        }
        Ok(())
    }

    fn write_group(&mut self) -> std::io::Result<()> {
        if self.columns.first().is_none_or(|c| c.is_empty()) {
            return Ok(());
        }
        if self.groups_in_part >= self.groups_per_file {
            self.next_part()?;
        }
        self.groups_in_part += 1;
        let mut group = self.writer.next_row_group().map_err(parquet_error)?;
        for values in &mut self.columns {
            let Some(mut column) = group.next_column().map_err(parquet_error)? else {
                break;
            };
            column
                .typed::<parquet::data_type::DoubleType>()
                .write_batch(values, None, None)
                .map_err(parquet_error)?;
            column.close().map_err(parquet_error)?;
            values.clear();
        }
        group.close().map_err(parquet_error)?;
        Ok(())
    }

    /// Writes the last rows and the file's footer.
    pub fn finish(mut self) -> std::io::Result<()> {
        self.write_group()?;
        self.writer.close().map_err(parquet_error)?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::run::Simulation;
    use parquet::file::reader::{FileReader, SerializedFileReader};

    #[test]
    fn a_long_log_goes_on_in_parts_each_a_whole_file_and_no_row_lost() {
        let text = "name = \"parts\"\nseed = 1\nduration_s = 2.5\n\
                    [initial]\naltitude_m = 10000.0\nairspeed_mps = 240.0\n";
        let loaded = ftc_scenario::from_text(text, "parts").unwrap();
        let dir = std::env::temp_dir().join(format!("ftc-parts-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let first = dir.join("log.parquet");
        // 250 cycles, 50 rows a group, 2 groups a file: 100 + 100 + 50 rows.
        let mut log = ParquetLog::create(&first).unwrap().with_parts(50, 2);
        let mut sim = Simulation::new(&loaded).unwrap();
        let mut times = Vec::new();
        while !sim.finished() {
            let record = *sim.step();
            times.push(record.t_s);
            log.write(&record).unwrap();
        }
        log.finish().unwrap();
        assert_eq!(times.len(), 250);
        let mut rows = Vec::new();
        for part in 1..=3 {
            let path = parquet_part_path(&first, part);
            let reader = SerializedFileReader::new(File::open(&path).unwrap()).unwrap();
            rows.push(reader.metadata().file_metadata().num_rows());
            let t = reader
                .get_row_iter(None)
                .unwrap()
                .map(|row| {
                    use parquet::record::RowAccessor;
                    row.unwrap().get_double(0).unwrap()
                })
                .collect::<Vec<_>>();
            let offset = 100 * (part as usize - 1);
            assert_eq!(t, times[offset..offset + t.len()], "part {part}");
        }
        assert_eq!(rows, [100, 100, 50]);
        assert!(!parquet_part_path(&first, 4).exists());
        assert_eq!(parquet_part_path(&first, 2), dir.join("log-2.parquet"));
        let _ = std::fs::remove_dir_all(&dir);
    }
}
