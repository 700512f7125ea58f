//! `runs.csv` on disk (issue 25): written in run order while the runs
//! complete, so the client holds only the rows that arrived before their turn,
//! and resumable: a campaign stopped anyhow (Ctrl-C, a killed client, a lost
//! connection) continues when the same command is run again into the same
//! folder. The rows already in the table are kept and not run again; a torn
//! last line (the client killed in the middle of writing it) is dropped and
//! its run done again. Since a run is a pure function of the spec, its index
//! and the FMUs, the finished table is the same bytes as an uninterrupted
//! one, provided it was made with the same spec, FMUs and runner: `runs.manifest`
//! beside the table records their SHA-256, and a table made with anything
//! else is refused with what differs, never mixed in.

use std::collections::BTreeMap;
use std::fs::{File, OpenOptions};
use std::io::{BufRead, BufReader, BufWriter, Seek, SeekFrom, Write};
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use sha2::{Digest, Sha256};

use super::table::fields;

/// The table's file name in the output folder.
pub const TABLE: &str = "runs.csv";
/// What the table was made with, beside it.
pub const MANIFEST: &str = "runs.manifest";

/// SHA-256 of `bytes`, in lowercase hexadecimal.
pub fn sha256(bytes: &[u8]) -> String {
    Sha256::digest(bytes).iter().map(|b| format!("{b:02x}")).collect()
}

/// SHA-256 of a file's contents.
pub fn sha256_file(path: &Path) -> Result<String, String> {
    let mut file = File::open(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut hasher = Sha256::new();
    let mut buffer = vec![0u8; 1 << 16];
    loop {
        let n = std::io::Read::read(&mut file, &mut buffer).map_err(|e| format!("{}: {e}", path.display()))?;
        if n == 0 {
            break;
        }
        hasher.update(&buffer[..n]);
    }
    Ok(hasher.finalize().iter().map(|b| format!("{b:02x}")).collect())
}

/// What a table is made with: `(what, SHA-256)` in a fixed order, e.g.
/// `("spec", …)`, `("runner heli-fmu", …)`, `("Helicopter.fmu", …)`.
#[derive(Debug, Clone, PartialEq)]
pub struct Manifest {
    pub entries: Vec<(String, String)>,
}

impl Manifest {
    /// The spec's text, the runner (this executable) and each FMU file.
    pub fn new(spec_text: &str, runner: &Path, fmus: &[(String, PathBuf)]) -> Result<Manifest, String> {
        let mut entries = vec![("spec".to_string(), sha256(spec_text.as_bytes()))];
        entries.push(("runner".to_string(), sha256_file(runner)?));
        for (name, path) in fmus {
            entries.push((name.clone(), sha256_file(path)?));
        }
        Ok(Manifest { entries })
    }

    fn text(&self) -> String {
        let mut text = String::from(
            "# heli-fmu campaign: SHA-256 of what runs.csv was made with; a resumed campaign must match it\n",
        );
        for (what, hash) in &self.entries {
            text.push_str(&format!("{what} = {hash}\n"));
        }
        text
    }

    fn parse(text: &str) -> Result<Manifest, String> {
        let mut entries = Vec::new();
        for line in text.lines().filter(|l| !l.starts_with('#') && !l.trim().is_empty()) {
            let (what, hash) = line.split_once(" = ").ok_or_else(|| format!("not a manifest line: {line:?}"))?;
            entries.push((what.to_string(), hash.to_string()));
        }
        Ok(Manifest { entries })
    }

    /// What differs between the table's manifest (`self`) and the campaign's.
    fn differences(&self, campaign: &Manifest) -> Vec<String> {
        let mut out = Vec::new();
        for (what, hash) in &campaign.entries {
            match self.entries.iter().find(|(w, _)| w == what) {
                Some((_, old)) if old == hash => {}
                Some((_, old)) => out.push(format!("the {what} differs (table: sha256 {old}, now: {hash})")),
                None => out.push(format!("the table was made without {what}")),
            }
        }
        for (what, _) in &self.entries {
            if !campaign.entries.iter().any(|(w, _)| w == what) {
                out.push(format!("the table was made with {what}, which this campaign does not use"));
            }
        }
        out
    }
}

/// Writes the rows of runs `next..end` in run order: a row that arrives
/// before its turn waits in memory until the rows before it are written.
pub struct TableWriter {
    path: PathBuf,
    /// None until the first row of a new table: a campaign that fails before
    /// its first run (an unreachable scheduler) leaves no table behind.
    file: Option<BufWriter<File>>,
    /// A new table's manifest and header, written with its first row.
    new_table: Option<(PathBuf, Manifest, String)>,
    next: u64,
    end: u64,
    waiting: BTreeMap<u64, String>,
    flushed: Instant,
}

/// How often the written rows are handed to the operating system at least
/// (what survives a killed client).
const FLUSH_EVERY: Duration = Duration::from_millis(200);

impl TableWriter {
    /// Opens the table of a campaign of `runs` runs in `dir`: a new one (its
    /// manifest first, then the header), or the partial (or finished) table
    /// a campaign with the same manifest left there, to be continued. With
    /// `fresh`, a table already there is discarded. Returns the writer and
    /// the number of runs the table already holds.
    pub fn open(
        dir: &Path,
        header: &str,
        manifest: &Manifest,
        runs: u64,
        fresh: bool,
    ) -> Result<(TableWriter, u64), String> {
        let path = dir.join(TABLE);
        let manifest_path = dir.join(MANIFEST);
        fn io(p: &Path) -> impl Fn(std::io::Error) -> String + '_ {
            move |e| format!("{}: {e}", p.display())
        }
        if fresh || !path.exists() {
            let mut writer = TableWriter::new(path, None, 0, runs);
            writer.new_table = Some((manifest_path, manifest.clone(), header.to_string()));
            return Ok((writer, 0));
        }
        let refuse = |why: String| {
            format!(
                "{} holds a table this campaign cannot continue: {why}. Run into another --out, or pass --fresh to \
                 discard it",
                dir.display()
            )
        };
        let recorded = match std::fs::read_to_string(&manifest_path) {
            Ok(text) => Manifest::parse(&text).map_err(|e| refuse(format!("{}: {e}", manifest_path.display())))?,
            Err(_) => return Err(refuse(format!("{MANIFEST} is missing, so what {TABLE} was made with is unknown"))),
        };
        let differences = recorded.differences(manifest);
        if !differences.is_empty() {
            return Err(refuse(differences.join("; ")));
        }
        let (done, keep) = complete_rows(&path, header, runs).map_err(refuse)?;
        let file = OpenOptions::new().write(true).open(&path).map_err(io(&path))?;
        file.set_len(keep).map_err(io(&path))?;
        let mut file = BufWriter::with_capacity(1 << 16, file);
        file.seek(SeekFrom::End(0)).map_err(io(&path))?;
        if keep == 0 {
            // Killed before its header was whole: nothing to keep.
            writeln!(file, "{header}").and_then(|()| file.flush()).map_err(io(&path))?;
        }
        Ok((TableWriter::new(path, Some(file), done, runs), done))
    }

    fn new(path: PathBuf, file: Option<BufWriter<File>>, next: u64, end: u64) -> Self {
        TableWriter { path, file, new_table: None, next, end, waiting: BTreeMap::new(), flushed: Instant::now() }
    }

    /// The table file, created (manifest first, then the header) if it is new.
    fn file(&mut self) -> Result<&mut BufWriter<File>, String> {
        if let Some((manifest_path, manifest, header)) = self.new_table.take() {
            write_atomically(&manifest_path, manifest.text().as_bytes())?;
            let io = |e: std::io::Error| format!("{}: {e}", self.path.display());
            let mut file = BufWriter::with_capacity(1 << 16, File::create(&self.path).map_err(io)?);
            writeln!(file, "{header}").and_then(|()| file.flush()).map_err(io)?;
            self.file = Some(file);
        }
        Ok(self.file.as_mut().expect("opened or created"))
    }

    /// The row of run `index` (no newline), in any order.
    pub fn push(&mut self, index: u64, row: String) -> Result<(), String> {
        if index < self.next || index >= self.end || self.waiting.contains_key(&index) {
            return Err(format!(
                "run {index} came back twice or outside the campaign's runs {}..{} (lost or duplicated rows)",
                self.next, self.end
            ));
        }
        if index != self.next {
            self.waiting.insert(index, row);
            return Ok(());
        }
        self.write(&row)?;
        while let Some(row) = self.waiting.remove(&self.next) {
            self.write(&row)?;
        }
        if self.flushed.elapsed() >= FLUSH_EVERY {
            self.flush()?;
            self.flushed = Instant::now();
        }
        Ok(())
    }

    fn write(&mut self, row: &str) -> Result<(), String> {
        let file = self.file()?;
        file.write_all(row.as_bytes())
            .and_then(|()| file.write_all(b"\n"))
            .map_err(|e| format!("{}: {e}", self.path.display()))?;
        self.next += 1;
        Ok(())
    }

    /// The rows waiting for their turn.
    #[cfg(test)]
    pub fn waiting(&self) -> usize {
        self.waiting.len()
    }

    /// Writes out what is buffered (what a resumed campaign keeps).
    pub fn flush(&mut self) -> Result<(), String> {
        match self.file.as_mut() {
            Some(file) => file.flush().map_err(|e| format!("{}: {e}", self.path.display())),
            None => Ok(()),
        }
    }

    /// Checks that every run was written, flushes and syncs the table.
    pub fn finish(mut self) -> Result<PathBuf, String> {
        if self.next != self.end {
            return Err(format!(
                "the table ends at run {} of {} ({} later rows waiting): rows were lost",
                self.next,
                self.end,
                self.waiting.len()
            ));
        }
        let path = self.path.clone();
        let file = self.file()?;
        file.flush().map_err(|e| format!("{}: {e}", path.display()))?;
        file.get_ref().sync_all().map_err(|e| format!("{}: {e}", path.display()))?;
        Ok(path)
    }
}

/// Reads a partial table: checks its header and that its rows are runs
/// 0, 1, 2, … with every column; a last line without its newline is torn
/// (the writer was killed there) and is dropped. Returns the number of
/// complete rows and the length of the file they fill.
fn complete_rows(path: &Path, header: &str, runs: u64) -> Result<(u64, u64), String> {
    let file = File::open(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut reader = BufReader::with_capacity(1 << 16, file);
    let mut line = Vec::new();
    let read = |reader: &mut BufReader<File>, line: &mut Vec<u8>| {
        line.clear();
        reader.read_until(b'\n', line).map_err(|e| format!("{}: {e}", path.display()))
    };
    let n = read(&mut reader, &mut line)?;
    if line.last() != Some(&b'\n') && header.as_bytes().starts_with(&line) {
        return Ok((0, 0)); // killed while writing the header
    }
    if line.last() != Some(&b'\n') || line[..n - 1] != *header.as_bytes() {
        return Err(format!("its header is not this campaign's columns ({TABLE} of another spec or version?)"));
    }
    let columns = header.split(',').count();
    let mut keep = n as u64;
    let mut done = 0u64;
    loop {
        let n = read(&mut reader, &mut line)?;
        if n == 0 || line.last() != Some(&b'\n') {
            break; // the end, or a torn last line
        }
        let text = std::str::from_utf8(&line[..n - 1]).map_err(|_| format!("row {} is not UTF-8", done + 1))?;
        let f = fields(text);
        if f.len() != columns || f[0] != done.to_string() {
            return Err(format!("line {} is not the row of run {done} with {columns} columns", done + 2));
        }
        done += 1;
        keep += n as u64;
        if done > runs {
            return Err(format!("it holds more rows than the spec's {runs} runs"));
        }
    }
    Ok((done, keep))
}

/// Writes `path` through a temporary file and a rename, so that it is
/// either the old or the new contents.
fn write_atomically(path: &Path, bytes: &[u8]) -> Result<(), String> {
    let temporary = path.with_extension("tmp");
    std::fs::write(&temporary, bytes)
        .and_then(|()| std::fs::rename(&temporary, path))
        .map_err(|e| format!("{}: {e}", path.display()))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn manifest(spec: &str) -> Manifest {
        Manifest { entries: vec![("spec".into(), sha256(spec.as_bytes())), ("Helicopter.fmu".into(), "ab".into())] }
    }

    fn folder(name: &str) -> PathBuf {
        let dir = std::env::temp_dir().join(format!("heli-table-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        dir
    }

    const HEADER: &str = "run,status,x";

    #[test]
    fn sha256_of_the_standard_test_vector() {
        // FIPS 180-2, appendix B.1: SHA-256("abc").
        assert_eq!(sha256(b"abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
    }

    #[test]
    fn rows_out_of_order_are_written_in_order() {
        let dir = folder("order");
        let (mut writer, done) = TableWriter::open(&dir, HEADER, &manifest("a"), 4, false).unwrap();
        assert_eq!(done, 0);
        for k in [2, 1, 3] {
            writer.push(k, format!("{k},ok,{}", k * 10)).unwrap();
        }
        assert_eq!(writer.waiting(), 3);
        writer.push(0, "0,ok,0".into()).unwrap();
        assert_eq!(writer.waiting(), 0);
        assert!(writer.push(2, "2,ok,20".into()).unwrap_err().contains("came back twice"));
        writer.finish().unwrap();
        assert_eq!(
            std::fs::read_to_string(dir.join(TABLE)).unwrap(),
            "run,status,x\n0,ok,0\n1,ok,10\n2,ok,20\n3,ok,30\n"
        );
    }

    #[test]
    fn a_torn_last_line_is_dropped_and_the_table_continued() {
        let dir = folder("torn");
        let (mut writer, _) = TableWriter::open(&dir, HEADER, &manifest("a"), 3, false).unwrap();
        writer.push(0, "0,ok,0".into()).unwrap();
        writer.flush().unwrap();
        drop(writer);
        // Killed in the middle of row 1.
        let mut file = OpenOptions::new().append(true).open(dir.join(TABLE)).unwrap();
        file.write_all(b"1,ok,1").unwrap();
        drop(file);
        let (mut writer, done) = TableWriter::open(&dir, HEADER, &manifest("a"), 3, false).unwrap();
        assert_eq!(done, 1);
        writer.push(2, "2,ok,20".into()).unwrap();
        writer.push(1, "1,ok,10".into()).unwrap();
        writer.finish().unwrap();
        assert_eq!(std::fs::read_to_string(dir.join(TABLE)).unwrap(), "run,status,x\n0,ok,0\n1,ok,10\n2,ok,20\n");
        // Finished: nothing left to run.
        let (writer, done) = TableWriter::open(&dir, HEADER, &manifest("a"), 3, false).unwrap();
        assert_eq!(done, 3);
        writer.finish().unwrap();
    }

    #[test]
    fn a_table_of_another_spec_or_fmu_is_refused_and_left_alone() {
        let dir = folder("refuse");
        let (mut writer, _) = TableWriter::open(&dir, HEADER, &manifest("a"), 3, false).unwrap();
        writer.push(0, "0,ok,0".into()).unwrap();
        writer.flush().unwrap();
        drop(writer);
        let before = std::fs::read(dir.join(TABLE)).unwrap();
        let error = TableWriter::open(&dir, HEADER, &manifest("b"), 3, false).err().unwrap();
        assert!(error.contains("the spec differs") && error.contains("--fresh"), "{error}");
        let mut other_fmu = manifest("a");
        other_fmu.entries[1].1 = "cd".into();
        let error = TableWriter::open(&dir, HEADER, &other_fmu, 3, false).err().unwrap();
        assert!(error.contains("the Helicopter.fmu differs (table: sha256 ab, now: cd)"), "{error}");
        let error = TableWriter::open(&dir, "run,status,y", &manifest("a"), 3, false).err().unwrap();
        assert!(error.contains("header"), "{error}");
        assert_eq!(std::fs::read(dir.join(TABLE)).unwrap(), before, "a refused table is not touched");
        // --fresh starts again.
        let (_, done) = TableWriter::open(&dir, HEADER, &manifest("b"), 3, true).unwrap();
        assert_eq!(done, 0);
    }

    #[test]
    fn a_corrupt_row_in_the_middle_is_refused() {
        let dir = folder("corrupt");
        std::fs::write(dir.join(TABLE), "run,status,x\n0,ok,0\n5,ok,1\n2,ok,2\n").unwrap();
        std::fs::write(dir.join(MANIFEST), manifest("a").text()).unwrap();
        let error = TableWriter::open(&dir, HEADER, &manifest("a"), 9, false).err().unwrap();
        assert!(error.contains("line 3 is not the row of run 1"), "{error}");
        std::fs::remove_file(dir.join(MANIFEST)).unwrap();
        let error = TableWriter::open(&dir, HEADER, &manifest("a"), 9, false).err().unwrap();
        assert!(error.contains("runs.manifest is missing"), "{error}");
    }
}
