//! ASPRS LAS 1.0-1.4 and LASzip (LAZ) through the `las` crate, plus a small LAS 1.4 writer.
//!
//! The `las` crate trusts a file's header (point counts, record lengths, EVLR sizes, the LAZ chunk
//! table) when it allocates, so [`read`] first checks those numbers against the file's size and
//! reads points in bounded chunks; a decoder panic on corrupt data is turned into an
//! [`Error::Parse`].

use std::fs::File;
use std::io::{BufReader, BufWriter, Read, Seek, SeekFrom};
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::Path;

use super::{MapFormat, MapInfo, PointCloud};
use crate::{Error, Result};

/// Points decoded per call into the `las` reader: bounds the transient buffer to ~64 MiB.
const CHUNK_POINTS: u64 = 1 << 20;

/// The size of an EVLR header (reserved, user id, record id, u64 length, description).
const EVLR_HEADER_LEN: u64 = 60;

/// Reads a LAS or LAZ file; whether it is compressed is decided by the file's own header, not by
/// `format` (the extension).
pub(crate) fn read(path: &Path, format: MapFormat) -> Result<PointCloud> {
    let file = File::open(path).map_err(|e| Error::io(path, e))?;
    let file_len = file.metadata().map_err(|e| Error::io(path, e))?.len();
    let mut file = BufReader::new(file);
    let laz_chunks = precheck(path, &mut file, file_len, format)?;
    file.seek(SeekFrom::Start(0))
        .map_err(|e| Error::io(path, e))?;
    match catch_unwind(AssertUnwindSafe(|| read_points(path, file, laz_chunks))) {
        Ok(result) => result,
        Err(_) => Err(Error::parse(
            path,
            None,
            "the LAS/LAZ decoder failed on malformed data; the file is corrupt: re-export it \
             (e.g. `pdal translate in.laz out.laz` or `las2las`)",
        )),
    }
}

/// Decodes the points of a file that passed [`precheck`]; `laz_chunks` is the chunk count of a
/// LAZ file's chunk table, where it has one.
fn read_points(path: &Path, file: BufReader<File>, laz_chunks: Option<u64>) -> Result<PointCloud> {
    let mut reader = las::Reader::new(file).map_err(|e| las_error(path, e))?;
    let header = reader.header().clone();
    let total = header.number_of_points();
    if let (Some(chunks), Ok(vlr)) = (laz_chunks, header.laz_vlr())
        && !vlr.uses_variable_size_chunks()
    {
        // Fixed-size chunks: the decoder would read the chunk table as points past the last one.
        let most = chunks.saturating_mul(u64::from(vlr.chunk_size()));
        if total > most {
            return Err(Error::parse(
                path,
                None,
                format!(
                    "the header declares {total} points but the LAZ data holds at most {most} \
                     ({chunks} chunks of {}); the header is wrong or the file truncated: \
                     re-export it",
                    vlr.chunk_size()
                ),
            ));
        }
    }
    let mut points: Vec<[f64; 3]> =
        Vec::with_capacity(usize::try_from(total.min(CHUNK_POINTS)).unwrap_or(0));
    let mut classes: Vec<u8> = Vec::with_capacity(points.capacity());
    let mut chunk = las::PointDataBuilder::new().for_header(&header).build();
    // At most 64 MiB of raw records at a time, whatever the record length (found by fuzzing: a
    // 400-byte LAZ file declaring long records made the chunk buffer 1.9 GB).
    let record_len = u64::from(header.point_format().len()).max(1);
    let per_chunk = CHUNK_POINTS.min((64 << 20) / record_len).max(1);
    let mut read_so_far = 0u64;
    while read_so_far < total {
        let n = reader
            .fill_points(per_chunk.min(total - read_so_far), &mut chunk)
            .map_err(|e| las_error(path, e))?;
        if n == 0 {
            break;
        }
        read_so_far += n;
        points.extend(
            chunk
                .x()
                .zip(chunk.y())
                .zip(chunk.z())
                .map(|((x, y), z)| [x, y, z]),
        );
        classes.extend(chunk.classification());
    }
    if read_so_far < total {
        return Err(Error::parse(
            path,
            None,
            format!(
                "the header declares {total} points but only {read_so_far} could be read; the \
                 file is truncated: copy or export it again"
            ),
        ));
    }
    let compressed = header.point_format().is_compressed;
    let version = header.version();
    let mut point_format = *header.point_format();
    point_format.is_compressed = false;
    let format_number = point_format.to_u8().unwrap_or(0);
    let (crs, units) = crs_and_units(&header);
    let info = MapInfo {
        path: path.to_path_buf(),
        format: if compressed {
            MapFormat::Laz
        } else {
            MapFormat::Las
        },
        variant: format!(
            "{} {}.{}, point format {format_number}",
            if compressed { "LAZ" } else { "LAS" },
            version.major,
            version.minor
        ),
        crs,
        units,
    };
    PointCloud::validated(points, Some(classes), info)
}

/// Checks the header's sizes against the file before the `las` crate allocates from them;
/// returns the chunk count of a LAZ chunk table, where there is one.
fn precheck<R: Read + Seek>(
    path: &Path,
    read: &mut R,
    file_len: u64,
    format: MapFormat,
) -> Result<Option<u64>> {
    let truncated = |what: &str| {
        Error::parse(
            path,
            None,
            format!("{what}; the file is truncated or not a LAS file: copy or export it again"),
        )
    };
    let mut signature = [0u8; 4];
    if file_len < 4 || read.read_exact(&mut signature).is_err() || &signature != b"LASF" {
        return Err(Error::parse(
            path,
            None,
            format!(
                "not a {} file: it does not start with the signature `LASF`; check the file or \
                 rename it to its real format's extension",
                format.name()
            ),
        ));
    }
    read.seek(SeekFrom::Start(0))
        .map_err(|e| Error::io(path, e))?;
    let raw = las::raw::Header::read_from(&mut *read).map_err(|e| match e {
        las::Error::Io(ref io) if io.kind() == std::io::ErrorKind::UnexpectedEof => {
            truncated("the file ends inside its header")
        }
        other => las_error(path, other),
    })?;
    // The spec's smallest header (1.0 to 1.2); `las` reads VLRs from wherever the field points
    // (found by fuzzing: a header size of 0 made the decoders take 14 GB).
    if raw.header_size < 227 {
        return Err(truncated(&format!(
            "the header states a header size of {} bytes, less than the 227 of any LAS version",
            raw.header_size
        )));
    }
    let offset = u64::from(raw.offset_to_point_data);
    if offset > file_len {
        return Err(truncated(&format!(
            "the header puts the point data at byte {offset}, past the end of the {file_len}-byte file"
        )));
    }
    let legacy = u64::from(raw.number_of_point_records);
    let count = match raw.large_file {
        Some(lf) if legacy == 0 => lf.number_of_point_records,
        _ => legacy,
    };
    let record_len = u64::from(raw.point_data_record_length);
    let point_bytes = count
        .checked_mul(record_len)
        .and_then(|b| b.checked_add(offset))
        .ok_or_else(|| truncated(&format!("the header declares an impossible {count} points")))?;
    let compressed = raw.point_data_record_format & 0xC0 != 0;
    if !compressed && point_bytes > file_len {
        return Err(truncated(&format!(
            "the header declares {count} points of {record_len} bytes, which needs {point_bytes} \
             bytes, but the file has {file_len}"
        )));
    }
    if let Some(evlr) = raw.evlr
        && evlr.start_of_first_evlr > 0
        && evlr.number_of_evlrs > 0
    {
        let start = evlr.start_of_first_evlr;
        let bad = || {
            truncated(&format!(
                "the header puts an extended VLR at byte {start}, which the file cannot hold"
            ))
        };
        if start
            .checked_add(EVLR_HEADER_LEN)
            .is_none_or(|end| end > file_len)
        {
            return Err(bad());
        }
        read.seek(SeekFrom::Start(start + 20))
            .map_err(|e| Error::io(path, e))?;
        let mut len = [0u8; 8];
        read.read_exact(&mut len).map_err(|e| Error::io(path, e))?;
        if u64::from_le_bytes(len) > file_len - start - EVLR_HEADER_LEN {
            return Err(bad());
        }
    }
    if compressed {
        let vlr = check_laz_chunk_size(path, read, &raw)?;
        let chunks = check_chunk_table(path, read, offset, file_len)?;
        if let (Some(vlr), Some(_)) = (vlr, chunks) {
            check_chunk_entries(path, read, &vlr, offset, file_len, &raw, count)?;
        }
        return Ok(chunks);
    }
    Ok(None)
}

/// The most bytes of raw records a fixed-size LAZ chunk may declare: `laz` reserves buffers of
/// the chunk's size before decoding (found by fuzzing: corrupt VLRs asked for 4 GB, or 67 million
/// points of 28 bytes). Writers use 50,000 points, a few MB.
const MAX_LAZ_CHUNK_BYTES: u64 = 256 << 20;

/// The most points a byte of a LAZ chunk may declare. LASzip's adaptive models cost some
/// hundredths of a bit per point at best (a few symbols a point, each model's likeliest symbol
/// at most 1 - 2^-15 or so); a flat grid of ground points, the most regular data a map holds,
/// packs 20 to 50 points a byte. This is a guard against garbage, well above both.
const MAX_LAZ_POINTS_PER_BYTE: u64 = 4096;

/// Refuses a chunk table whose chunks hold more bytes than the file, or more points than
/// [`MAX_LAZ_CHUNK_BYTES`] of records: the parallel decoder reserves both before decoding (found
/// by fuzzing: a corrupt table asked for 4 GB). The table itself is read with `laz`'s own reader,
/// after [`check_chunk_table`] has bounded its length; a table `laz` cannot read is left for the
/// decoder to report.
fn check_chunk_entries<R: Read + Seek>(
    path: &Path,
    read: &mut R,
    vlr: &laz::LazVlr,
    offset: u64,
    file_len: u64,
    raw: &las::raw::Header,
    total: u64,
) -> Result<()> {
    if read.seek(SeekFrom::Start(offset)).is_err() {
        return Ok(());
    }
    let corrupt = |what: &str| {
        Error::parse(
            path,
            None,
            format!(
                "{what}; the file is corrupt: re-export it (e.g. `pdal translate in.laz out.laz`)"
            ),
        )
    };
    // `laz` panics on some corrupt tables (found by fuzzing: an index out of bounds in its
    // arithmetic decoder), so its reader runs under catch_unwind here too.
    let table = match catch_unwind(AssertUnwindSafe(|| {
        laz::laszip::ChunkTable::read_from(&mut *read, vlr)
    })) {
        Ok(Ok(table)) => table,
        Ok(Err(_)) => return Ok(()), // The decoder reports it.
        Err(_) => return Err(corrupt("the LAZ chunk table cannot be decoded")),
    };
    let record = u64::from(raw.point_data_record_length).max(1);
    // The table must account for the header's points (found by fuzzing: a 500-byte file
    // declaring hundreds of millions of points decoded garbage into 14 GB). With fixed-size
    // chunks every entry counts a whole chunk, so the sum may exceed the header's, never fall
    // short of it.
    let fixed = !vlr.uses_variable_size_chunks();
    let listed = table
        .as_ref()
        .iter()
        .fold(0u64, |n, e| n.saturating_add(e.point_count));
    if total > listed {
        return Err(corrupt(&format!(
            "the header declares {total} points, its LAZ chunk table only {listed}"
        )));
    }
    let entries = table.as_ref().len();
    let mut bytes = 0u64;
    for (i, e) in table.as_ref().iter().enumerate() {
        bytes = bytes.saturating_add(e.byte_count);
        // A fixed-size table's last entry counts a whole chunk for what may be a few points.
        let dense = !(fixed && i + 1 == entries)
            && e.point_count > e.byte_count.max(1).saturating_mul(MAX_LAZ_POINTS_PER_BYTE);
        if bytes > file_len || e.point_count.saturating_mul(record) > MAX_LAZ_CHUNK_BYTES || dense {
            return Err(Error::parse(
                path,
                None,
                format!(
                    "the LAZ chunk table's chunk {i} declares {} points in {} bytes, more than the {file_len}-byte file can hold; the file is corrupt: re-export it",
                    e.point_count, e.byte_count
                ),
            ));
        }
    }
    Ok(())
}

/// Refuses a LAZ VLR (`laszip encoded`, record 22204) whose fixed chunk size is absurd; returns
/// the VLR where `laz` can read it.
fn check_laz_chunk_size<R: Read + Seek>(
    path: &Path,
    read: &mut R,
    raw: &las::raw::Header,
) -> Result<Option<laz::LazVlr>> {
    let mut at = u64::from(raw.header_size);
    for _ in 0..raw.number_of_variable_length_records {
        let mut head = [0u8; 54];
        if read.seek(SeekFrom::Start(at)).is_err() || read.read_exact(&mut head).is_err() {
            return Ok(None); // The reader reports the short VLR itself.
        }
        let length = u64::from(u16::from_le_bytes([head[20], head[21]]));
        let record = u16::from_le_bytes([head[18], head[19]]);
        if head[2..16] == *b"laszip encoded" && record == 22204 && length >= 16 {
            let mut data = vec![0u8; length as usize];
            if read.read_exact(&mut data).is_err() {
                return Ok(None);
            }
            let chunk = u64::from(u32::from_le_bytes([data[12], data[13], data[14], data[15]]));
            let bytes = chunk * u64::from(raw.point_data_record_length).max(1);
            if chunk != u64::from(u32::MAX) && bytes > MAX_LAZ_CHUNK_BYTES {
                return Err(Error::parse(
                    path,
                    None,
                    format!(
                        "the LAZ header declares chunks of {chunk} points ({bytes} bytes of records; writers use 50,000 points); the file is corrupt: re-export it"
                    ),
                ));
            }
            return Ok(laz::LazVlr::read_from(data.as_slice()).ok());
        }
        at += 54 + length;
    }
    Ok(None)
}

/// Bounds the LAZ chunk count before `laz` pre-allocates its table: every chunk starts with a
/// raw point of 20 bytes or more, so a file cannot hold more than `len / 16` chunks. Returns the
/// chunk count where the table is found.
fn check_chunk_table<R: Read + Seek>(
    path: &Path,
    read: &mut R,
    offset: u64,
    file_len: u64,
) -> Result<Option<u64>> {
    let read_u64_at = |read: &mut R, at: u64| -> Option<u64> {
        read.seek(SeekFrom::Start(at)).ok()?;
        let mut b = [0u8; 8];
        read.read_exact(&mut b).ok()?;
        Some(u64::from_le_bytes(b))
    };
    let Some(mut table) = read_u64_at(read, offset) else {
        return Ok(None); // `laz` reports the missing data itself.
    };
    if (table as i64) <= offset as i64 {
        match file_len
            .checked_sub(8)
            .and_then(|end| read_u64_at(read, end))
        {
            Some(t) if (t as i64) > offset as i64 => table = t,
            _ => return Ok(None),
        }
    }
    // The table starts with a u32 version and the u32 chunk count.
    let chunks = read_u64_at(read, table).map(|v| v >> 32);
    if let Some(chunks) = chunks
        && chunks > file_len / 16
    {
        return Err(Error::parse(
            path,
            None,
            format!(
                "the LAZ chunk table declares {chunks} chunks, more than a {file_len}-byte file can \
                 hold; the file is corrupt: re-export it"
            ),
        ));
    }
    Ok(chunks)
}

/// Turns a `las` crate error into ours.
fn las_error(path: &Path, e: las::Error) -> Error {
    match e {
        las::Error::Io(io) if io.kind() == std::io::ErrorKind::UnexpectedEof => Error::parse(
            path,
            None,
            "the file ends before all its points; it is truncated: copy or export it again",
        ),
        las::Error::Io(io) => Error::io(path, io),
        las::Error::LasZipError(laz) => Error::parse(
            path,
            None,
            format!(
                "cannot decompress the LAZ data ({laz}); the file is truncated, corrupt or uses an \
                 unsupported LASzip variant: re-export it, e.g. with `pdal translate`"
            ),
        ),
        other => Error::parse(
            path,
            None,
            format!("malformed LAS/LAZ file: {other}; check it with `lasinfo` or `pdal info`"),
        ),
    }
}

/// The CRS text and linear units a LAS header states.
fn crs_and_units(header: &las::Header) -> (Option<String>, Option<String>) {
    let wkt_vlr = header.all_vlrs().find(|v| v.is_wkt_crs()).or_else(|| {
        // liblas wrote WKT under its own user id before LAS 1.4 standardised it.
        header
            .all_vlrs()
            .find(|v| v.user_id.eq_ignore_ascii_case("liblas") && v.record_id == 2112)
    });
    if let Some(vlr) = wkt_vlr {
        let text = String::from_utf8_lossy(&vlr.data);
        let wkt = text
            .trim_matches(|c: char| c == '\0' || c.is_whitespace())
            .to_string();
        if !wkt.is_empty() {
            let units = wkt_linear_unit(&wkt);
            return (Some(wkt), units);
        }
    }
    if let Some(vlr) = header
        .all_vlrs()
        .find(|v| v.user_id.eq_ignore_ascii_case("LASF_Projection") && v.record_id == 34735)
    {
        let keys = geo_keys(&vlr.data);
        let key = |id: u16| keys.iter().find(|k| k.0 == id).map(|k| k.1);
        let code = key(3072)
            .filter(|c| (1..32767).contains(c))
            .or_else(|| key(2048).filter(|c| (1..32767).contains(c)));
        let crs = match code {
            Some(c) => format!("EPSG:{c}"),
            None => "GeoTIFF keys".to_string(),
        };
        let units = key(3076).and_then(|u| match u {
            9001 => Some("metre".to_string()),
            9002 => Some("foot".to_string()),
            9003 => Some("US survey foot".to_string()),
            _ => None,
        });
        return (Some(crs), units);
    }
    (None, None)
}

/// The (key id, value) pairs of a GeoKeyDirectory whose values are stored inline.
fn geo_keys(data: &[u8]) -> Vec<(u16, u16)> {
    let shorts: Vec<u16> = data
        .chunks_exact(2)
        .map(|b| u16::from_le_bytes([b[0], b[1]]))
        .collect();
    let n = shorts.get(3).copied().unwrap_or(0) as usize;
    shorts
        .get(4..)
        .unwrap_or(&[])
        .chunks_exact(4)
        .take(n)
        .filter(|k| k[1] == 0)
        .map(|k| (k[0], k[3]))
        .collect()
}

/// The linear unit of a WKT CRS: the last `UNIT["..."]` inside the outermost projected CRS (the
/// angular unit of its base geographic CRS comes first), else the last one of the whole text.
fn wkt_linear_unit(wkt: &str) -> Option<String> {
    let upper = wkt.to_ascii_uppercase();
    let span = ["PROJCS[", "PROJCRS[", "PROJECTEDCRS["]
        .iter()
        .filter_map(|k| upper.find(k))
        .min()
        .map(|start| {
            let mut depth = 0usize;
            let mut end = wkt.len();
            for (i, b) in wkt.bytes().enumerate().skip(start) {
                match b {
                    b'[' | b'(' => depth += 1,
                    b']' | b')' => {
                        depth = depth.saturating_sub(1);
                        if depth == 0 {
                            end = i;
                            break;
                        }
                    }
                    _ => {}
                }
            }
            (start, end)
        })
        .unwrap_or((0, wkt.len()));
    let region = upper.get(span.0..span.1)?;
    let at = region.rfind("UNIT[")?;
    let rest = wkt.get(span.0 + at + 5..)?;
    let rest = rest.trim_start().strip_prefix('"')?;
    let name = &rest[..rest.find('"')?];
    (!name.is_empty()).then(|| name.to_string())
}

/// Writes `points` as LAS 1.4 point format 6, LAZ-compressed when `path` ends in `.laz`, with a
/// 0.001 scale and offsets at the floor of the minimum. Classification defaults to 1
/// (unclassified). The file appears atomically: it is written next to `path` and renamed.
///
/// # Errors
/// [`Error::InvalidField`] when `classification` has another length than `points`, a coordinate
/// is not finite, or the extent exceeds what 32-bit millimetre integers hold (about ±2000 km);
/// [`Error::Io`] when the file cannot be written.
pub fn write(path: &Path, points: &[[f64; 3]], classification: Option<&[u8]>) -> Result<()> {
    if let Some(c) = classification
        && c.len() != points.len()
    {
        return Err(Error::field(
            "classification",
            format!(
                "has {} values for {} points; pass one class per point or none",
                c.len(),
                points.len()
            ),
        ));
    }
    super::check_finite(points)?;
    let bounds = super::Bounds::of(points).unwrap_or(super::Bounds {
        min: [0.0; 3],
        max: [0.0; 3],
    });
    let scale = 0.001;
    let offset = bounds.min.map(f64::floor);
    for (a, &o) in offset.iter().enumerate() {
        if (bounds.max[a] - o) / scale > f64::from(i32::MAX) {
            return Err(Error::field(
                "points",
                format!(
                    "span {:.3} along axis {a}, more than LAS's 32-bit integers hold at a 0.001 \
                     scale; split the map into tiles",
                    bounds.max[a] - bounds.min[a]
                ),
            ));
        }
    }
    let compress = path
        .extension()
        .and_then(|e| e.to_str())
        .is_some_and(|e| e.eq_ignore_ascii_case("laz"));
    let mut builder = las::Builder::from((1, 4));
    builder.generating_software = "roadsight".to_string();
    let las_err =
        |e: las::Error| Error::parse(path, None, format!("cannot build the LAS header: {e}"));
    builder.point_format = las::point::Format::new(6).map_err(las_err)?;
    builder.point_format.is_compressed = compress;
    let t = |o: f64| las::Transform { scale, offset: o };
    builder.transforms = las::Vector {
        x: t(offset[0]),
        y: t(offset[1]),
        z: t(offset[2]),
    };
    let header = builder.into_header().map_err(las_err)?;

    crate::fsutil::write_atomically(path, |tmp| {
        let file = File::create(tmp).map_err(|e| Error::io(tmp, e))?;
        let werr = |e: las::Error| match e {
            las::Error::Io(io) => Error::io(tmp, io),
            other => Error::parse(tmp, None, format!("cannot write LAS data: {other}")),
        };
        let mut writer = las::Writer::new(BufWriter::new(file), header.clone()).map_err(werr)?;
        const RECORD: usize = 30;
        let chunk_len = 1 << 16;
        for (ci, chunk) in points.chunks(chunk_len).enumerate() {
            let mut bytes = Vec::with_capacity(chunk.len() * RECORD);
            for (j, p) in chunk.iter().enumerate() {
                let class = classification.map_or(1, |c| c[ci * chunk_len + j]);
                for a in 0..3 {
                    let v = ((p[a] - offset[a]) / scale).round() as i32;
                    bytes.extend_from_slice(&v.to_le_bytes());
                }
                bytes.extend_from_slice(&0u16.to_le_bytes()); // intensity
                bytes.push(0x11); // return 1 of 1
                bytes.push(0); // flags
                bytes.push(class);
                bytes.push(0); // user data
                bytes.extend_from_slice(&0i16.to_le_bytes()); // scan angle
                bytes.extend_from_slice(&0u16.to_le_bytes()); // point source id
                bytes.extend_from_slice(&0f64.to_le_bytes()); // gps time
            }
            let data = las::PointDataBuilder::new()
                .for_header(writer.header())
                .build_from_bytes(bytes)
                .map_err(werr)?;
            writer.write_points(&data).map_err(werr)?;
        }
        let mut inner = writer.into_inner().map_err(werr)?;
        std::io::Write::flush(&mut inner).map_err(|e| Error::io(tmp, e))?;
        inner
            .into_inner()
            .map_err(|e| Error::io(tmp, e.into_error()))?
            .sync_all()
            .map_err(|e| Error::io(tmp, e))
    })
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::expect_used)]
mod tests {
    use super::*;

    fn cloud(n: usize) -> Vec<[f64; 3]> {
        (0..n)
            .map(|i| {
                let f = i as f64;
                [
                    500_000.0 + f * 0.25,
                    4_000_000.0 + (f * 0.7).sin() * 10.0,
                    12.0 + f * 0.001,
                ]
            })
            .collect()
    }

    fn assert_close(a: &[[f64; 3]], b: &[[f64; 3]], tol: f64) {
        assert_eq!(a.len(), b.len());
        for (p, q) in a.iter().zip(b) {
            for k in 0..3 {
                assert!((p[k] - q[k]).abs() <= tol, "{p:?} vs {q:?}");
            }
        }
    }

    /// A LAS 1.2 point format 1 file written by the `las` crate itself, with GeoTIFF keys.
    fn write_las12(path: &Path, points: &[[f64; 3]], geokeys: Option<&[u16]>) {
        let mut b = las::Builder::from((1, 2));
        b.point_format = las::point::Format::new(1).unwrap();
        b.transforms = las::Vector {
            x: las::Transform {
                scale: 0.01,
                offset: 500_000.0,
            },
            y: las::Transform {
                scale: 0.01,
                offset: 4_000_000.0,
            },
            z: las::Transform {
                scale: 0.01,
                offset: 0.0,
            },
        };
        if let Some(keys) = geokeys {
            b.vlrs.push(las::Vlr {
                user_id: "LASF_Projection".into(),
                record_id: 34735,
                description: "GeoKeyDirectoryTag".into(),
                data: keys.iter().flat_map(|k| k.to_le_bytes()).collect(),
            });
        }
        let mut w = las::Writer::from_path(path, b.into_header().unwrap()).unwrap();
        for (i, p) in points.iter().enumerate() {
            w.write_point(las::Point {
                x: p[0],
                y: p[1],
                z: p[2],
                return_number: 1,
                number_of_returns: 1,
                classification: las::point::Classification::new((i % 3) as u8 + 1).unwrap(),
                gps_time: Some(i as f64),
                ..Default::default()
            })
            .unwrap();
        }
        w.close().unwrap();
    }

    #[test]
    fn a_laz_of_very_regular_points_reads_back() {
        // A flat grid of ground, as `site from-osm` writes: LASzip packs it to about 50 points
        // a byte, which an earlier bound on the header's points (16 a byte) refused.
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("ground.laz");
        let pts: Vec<[f64; 3]> = (0..300_000)
            .map(|i| [(i % 600) as f64 * 0.2, (i / 600) as f64 * 0.2, 0.0])
            .collect();
        write(&path, &pts, None).unwrap();
        let len = std::fs::metadata(&path).unwrap().len();
        assert!(pts.len() as u64 > 16 * len, "{len} bytes");
        let pc = read(&path, MapFormat::Laz).unwrap();
        assert_eq!(pc.points.len(), pts.len());
        assert_close(&pc.points, &pts, 1e-6);
    }

    #[test]
    fn las12_with_geokeys() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("a.las");
        let pts: Vec<[f64; 3]> = cloud(100)
            .iter()
            .map(|p| p.map(|c| (c * 100.0).round() / 100.0))
            .collect();
        // version 1.1.0, 3 keys: GTModelType=1, ProjectedCSType=26910, ProjLinearUnits=9001
        let keys = [
            1, 1, 0, 3, 1024, 0, 1, 1, 3072, 0, 1, 26910, 3076, 0, 1, 9001,
        ];
        write_las12(&path, &pts, Some(&keys));
        let pc = read(&path, MapFormat::Las).unwrap();
        assert_eq!(pc.info.variant, "LAS 1.2, point format 1");
        assert_eq!(pc.info.format, MapFormat::Las);
        assert_eq!(pc.info.crs.as_deref(), Some("EPSG:26910"));
        assert_eq!(pc.info.units.as_deref(), Some("metre"));
        assert_close(&pc.points, &pts, 1e-6);
        let classes = pc.classification.unwrap();
        assert_eq!(&classes[..4], &[1, 2, 3, 1]);
    }

    #[test]
    fn geokeys_without_epsg_code() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("a.las");
        let keys = [1, 1, 0, 2, 3072, 0, 1, 32767, 3076, 0, 1, 9003];
        write_las12(&path, &cloud(3), Some(&keys));
        let pc = read(&path, MapFormat::Las).unwrap();
        assert_eq!(pc.info.crs.as_deref(), Some("GeoTIFF keys"));
        assert_eq!(pc.info.units.as_deref(), Some("US survey foot"));
        write_las12(&path, &cloud(3), None);
        let pc = read(&path, MapFormat::Las).unwrap();
        assert_eq!(pc.info.crs, None);
        assert_eq!(pc.info.units, None);
    }

    #[test]
    fn las14_round_trip_with_classification() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("out.las");
        let pts = cloud(1000);
        let classes: Vec<u8> = (0..1000).map(|i| (i % 200) as u8).collect();
        write(&path, &pts, Some(&classes)).unwrap();
        let pc = read(&path, MapFormat::Las).unwrap();
        assert_eq!(pc.info.variant, "LAS 1.4, point format 6");
        assert_close(&pc.points, &pts, 0.0005 + 1e-9);
        assert_eq!(pc.classification.unwrap(), classes);
        // no temporary file is left behind
        let names: Vec<_> = std::fs::read_dir(dir.path())
            .unwrap()
            .map(|e| e.unwrap().file_name())
            .collect();
        assert_eq!(names.len(), 1, "{names:?}");
    }

    #[test]
    fn laz_round_trip() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("out.LAZ");
        let pts = cloud(70_000); // more than one 50 000-point chunk
        write(&path, &pts, None).unwrap();
        let pc = read(&path, MapFormat::Laz).unwrap();
        assert_eq!(pc.info.format, MapFormat::Laz);
        assert_eq!(pc.info.variant, "LAZ 1.4, point format 6");
        assert_close(&pc.points, &pts, 0.0005 + 1e-9);
        assert!(pc.classification.unwrap().iter().all(|&c| c == 1));
        let las_len = {
            let p = dir.path().join("out.las");
            write(&p, &pts, None).unwrap();
            std::fs::metadata(p).unwrap().len()
        };
        assert!(std::fs::metadata(&path).unwrap().len() < las_len / 2);
    }

    #[test]
    fn laz12_written_by_las_crate() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("a.laz");
        let pts: Vec<[f64; 3]> = cloud(500)
            .iter()
            .map(|p| p.map(|c| (c * 100.0).round() / 100.0))
            .collect();
        write_las12(&path, &pts, None);
        let pc = read(&path, MapFormat::Laz).unwrap();
        assert_eq!(pc.info.variant, "LAZ 1.2, point format 1");
        assert_close(&pc.points, &pts, 1e-6);
    }

    #[test]
    fn wkt_vlr_gives_crs_and_units() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("w.las");
        let wkt = "PROJCS[\"NAD83 / Oregon GIC Lambert (ft)\",GEOGCS[\"NAD83\",UNIT[\"degree\",0.0174]],\
                   PROJECTION[\"Lambert\"],UNIT[\"US survey foot\",0.3048006096012192],AXIS[\"X\",EAST]]";
        let mut b = las::Builder::from((1, 4));
        b.point_format = las::point::Format::new(6).unwrap();
        let mut data = wkt.as_bytes().to_vec();
        data.extend([0, 0, 0]);
        b.vlrs.push(las::Vlr {
            user_id: "LASF_Projection".into(),
            record_id: 2112,
            description: "WKT".into(),
            data,
        });
        let mut w = las::Writer::from_path(&path, b.into_header().unwrap()).unwrap();
        w.write_point(las::Point {
            x: 1.0,
            y: 2.0,
            z: 3.0,
            return_number: 1,
            number_of_returns: 1,
            gps_time: Some(0.0),
            ..Default::default()
        })
        .unwrap();
        w.close().unwrap();
        let pc = read(&path, MapFormat::Las).unwrap();
        assert_eq!(pc.info.crs.as_deref(), Some(wkt));
        assert_eq!(pc.info.units.as_deref(), Some("US survey foot"));
    }

    #[test]
    fn wkt_units() {
        let compd = "COMPD_CS[\"x\",PROJCS[\"UTM 10N\",GEOGCS[\"WGS 84\",UNIT[\"degree\",0.01]],\
                     UNIT[\"metre\",1,AUTHORITY[\"EPSG\",\"9001\"]]],VERT_CS[\"NAVD88\",UNIT[\"foot\",0.3048]]]";
        assert_eq!(wkt_linear_unit(compd).as_deref(), Some("metre"));
        let geog = "GEOGCS[\"WGS 84\",DATUM[\"x\"],UNIT[\"degree\",0.0174]]";
        assert_eq!(wkt_linear_unit(geog).as_deref(), Some("degree"));
        let wkt2 = "PROJCRS[\"x\",BASEGEOGCRS[\"y\",ANGLEUNIT[\"degree\",0.01]],CS[Cartesian,2],\
                    AXIS[\"e\",east,LENGTHUNIT[\"metre\",1]],AXIS[\"n\",north,LENGTHUNIT[\"metre\",1]]]";
        assert_eq!(wkt_linear_unit(wkt2).as_deref(), Some("metre"));
        assert_eq!(wkt_linear_unit("LOCAL_CS[\"x\"]"), None);
        assert_eq!(wkt_linear_unit("PROJCS[\"x\",UNIT[\""), None);
        assert_eq!(wkt_linear_unit(""), None);
    }

    #[test]
    fn autzen_fixture() {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/autzen_small.laz");
        if !path.exists() {
            eprintln!("skipping: {} is missing", path.display());
            return;
        }
        let pc = read(&path, MapFormat::Laz).unwrap();
        assert_eq!(pc.points.len(), 2000);
        assert_eq!(pc.info.variant, "LAZ 1.2, point format 3");
        assert!(
            pc.info
                .crs
                .as_deref()
                .unwrap()
                .starts_with("PROJCS[\"NAD_1983_HARN_Lambert_Conformal_Conic\"")
        );
        assert_eq!(pc.info.units.as_deref(), Some("foot"));
        let b = pc.bounds();
        assert!(b.min[0] > 636_000.0 && b.max[0] < 637_200.0, "{b:?}");
    }

    /// Regenerates `tests/fixtures/autzen_small.laz` from the PDAL test file: the first 2000 points,
    /// the original header and VLRs (so the CRS survives).
    #[test]
    #[ignore = "writes a fixture; run by hand with --ignored"]
    fn make_autzen_fixture() {
        let src = "/work/shared/data/las/autzen_trim.laz";
        let mut reader = las::Reader::from_path(src).unwrap();
        let mut header = reader.header().clone();
        header.clear();
        let mut builder = las::Builder::from(header);
        builder
            .vlrs
            .retain(|v| !(v.user_id == "laszip encoded" && v.record_id == 22204));
        let out = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/autzen_small.laz");
        std::fs::create_dir_all(out.parent().unwrap()).unwrap();
        let data = reader.read_points(2000).unwrap();
        let mut w = las::Writer::from_path(&out, builder.into_header().unwrap()).unwrap();
        w.write_points(&data).unwrap();
        w.close().unwrap();
    }

    fn patched(bytes: &[u8], at: usize, value: &[u8]) -> Vec<u8> {
        let mut b = bytes.to_vec();
        b[at..at + value.len()].copy_from_slice(value);
        b
    }

    fn read_bytes(dir: &Path, name: &str, bytes: &[u8]) -> Result<PointCloud> {
        let path = dir.join(name);
        std::fs::write(&path, bytes).unwrap();
        let format = MapFormat::from_path(&path).unwrap();
        read(&path, format)
    }

    #[test]
    fn malformed_files_are_errors() {
        let dir = tempfile::tempdir().unwrap();
        let d = dir.path();
        let good = d.join("good.las");
        write(&good, &cloud(100), None).unwrap();
        let las = std::fs::read(&good).unwrap();

        assert!(matches!(
            read_bytes(d, "e.las", b""),
            Err(Error::Parse { .. })
        ));
        assert!(matches!(
            read_bytes(d, "g.las", b"hello world, not a las file at all"),
            Err(Error::Parse { .. })
        ));
        assert!(matches!(
            read_bytes(d, "h.las", &las[..100]),
            Err(Error::Parse { .. })
        ));
        let e = read_bytes(d, "t.las", &las[..las.len() - 10]).unwrap_err();
        assert!(e.to_string().contains("truncated"), "{e}");
        // legacy and 1.4 point counts that lie
        let e = read_bytes(d, "c.las", &patched(&las, 107, &1000u32.to_le_bytes())).unwrap_err();
        assert!(e.to_string().contains("1000 points"), "{e}");
        assert!(read_bytes(d, "c2.las", &patched(&las, 107, &u32::MAX.to_le_bytes())).is_err());
        let huge = patched(
            &patched(&las, 107, &0u32.to_le_bytes()),
            247,
            &(u64::MAX / 3).to_le_bytes(),
        );
        assert!(matches!(
            read_bytes(d, "c3.las", &huge),
            Err(Error::Parse { .. })
        ));
        // an EVLR that claims to be huge
        let evlr = patched(
            &patched(&las, 235, &(las.len() as u64 - 60).to_le_bytes()),
            243,
            &1u32.to_le_bytes(),
        );
        assert!(read_bytes(d, "v.las", &evlr).is_err());
        // point data past the end of the file
        assert!(read_bytes(d, "o.las", &patched(&las, 96, &u32::MAX.to_le_bytes())).is_err());
        // a NaN scale makes every coordinate NaN
        let e = read_bytes(d, "n.las", &patched(&las, 131, &f64::NAN.to_le_bytes())).unwrap_err();
        assert!(e.to_string().contains("non-finite"), "{e}");
        // zero points
        let empty = d.join("empty.las");
        write(&empty, &[], None).unwrap();
        assert!(matches!(
            read(&empty, MapFormat::Las),
            Err(Error::EmptyMap { .. })
        ));
    }

    #[test]
    fn malformed_laz_is_an_error() {
        let dir = tempfile::tempdir().unwrap();
        let d = dir.path();
        for (name, pts) in [("a.laz", cloud(3000)), ("b.laz", cloud(60_000))] {
            let good = d.join(name);
            write(&good, &pts, None).unwrap();
            let laz = std::fs::read(&good).unwrap();
            let offset = u32::from_le_bytes(laz[96..100].try_into().unwrap()) as usize;
            for cut in [
                offset - 3,
                offset + 4,
                offset + 8,
                offset + 100,
                laz.len() / 2,
                laz.len() - 9,
                laz.len() - 1,
            ] {
                assert!(read_bytes(d, "t.laz", &laz[..cut]).is_err(), "cut at {cut}");
            }
            for count in [
                pts.len() as u32 + 1,
                pts.len() as u32 * 2,
                200_000,
                u32::MAX,
            ] {
                let lying = patched(&laz, 107, &count.to_le_bytes());
                assert!(read_bytes(d, "c.laz", &lying).is_err(), "count {count}");
                let lying = patched(
                    &patched(&laz, 107, &0u32.to_le_bytes()),
                    247,
                    &u64::from(count).to_le_bytes(),
                );
                assert!(read_bytes(d, "c.laz", &lying).is_err(), "count {count}");
            }
            // a chunk table that claims billions of chunks
            let table = u64::from_le_bytes(laz[offset..offset + 8].try_into().unwrap()) as usize;
            let bad = patched(&laz, table + 4, &u32::MAX.to_le_bytes());
            assert!(read_bytes(d, "k.laz", &bad).is_err());
        }
    }

    /// Flips bytes all over valid files: every outcome must be a value, never a panic.
    #[test]
    fn corrupted_bytes_never_panic() {
        let dir = tempfile::tempdir().unwrap();
        let d = dir.path();
        for name in ["f.las", "f.laz"] {
            let good = d.join(name);
            write(&good, &cloud(2000), None).unwrap();
            let bytes = std::fs::read(&good).unwrap();
            let mut state = 0x2545_f491_4f6c_dd1du64;
            for _ in 0..150 {
                let mut b = bytes.clone();
                for _ in 0..4 {
                    state ^= state << 13;
                    state ^= state >> 7;
                    state ^= state << 17;
                    let i = (state as usize)
                        % b.len().min(if state.is_multiple_of(2) {
                            400
                        } else {
                            usize::MAX
                        });
                    b[i] = (state >> 32) as u8;
                }
                let _ = read_bytes(d, name, &b);
            }
        }
    }
}
