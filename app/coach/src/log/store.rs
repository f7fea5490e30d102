//! The log's SQLite database.
//!
//! - Write-ahead logging (`journal_mode = WAL`) with `synchronous = FULL`: a committed change is on
//!   disk before the command returns, and a process killed mid-write leaves the last committed state
//!   (SQLite rolls the unfinished transaction back when the database is next opened).
//! - Every change is one transaction begun `IMMEDIATE`: it takes the write lock at the start, so a
//!   second writer waits on the busy timeout instead of failing half way with `SQLITE_BUSY`.
//! - The busy timeout (30 s) makes two splashlab processes writing at once both succeed: the second
//!   waits for the first's transaction to commit.
//! - The schema is versioned with `PRAGMA user_version`; [`MIGRATIONS`] are applied in order, in one
//!   transaction, by the first process that opens an older database for writing. A database from a
//!   newer splashlab, or with a negative version, is refused rather than misread, and is refused
//!   before anything is changed in it (the journal mode included). An SQLite file of another
//!   program (tables but no version) is refused too.
//! - Read-only commands ([`Store::read`]) open the file read-only and leave nothing behind: a log
//!   shared between users stays writable by its owner after another user has listed it, and a log
//!   in a read-only directory can be listed. A missing log is reported, not created.
//! - Athlete names are matched by [`athlete_key`] (Unicode case folding over NFKC), stored in its
//!   own column since schema version 2; the name as typed is kept for display.
//! - A stored row that does not read back (changed by another program) is an error naming its
//!   id, never a panic.

use chrono::NaiveDateTime;
use rusqlite::functions::FunctionFlags;
use rusqlite::{params, Connection, OpenFlags, OptionalExtension, Row, TransactionBehavior};
use std::path::{Path, PathBuf};
use std::time::Duration;

use super::error::LogError;
use super::model::{athlete_key, format_at, Attempt, NewAttempt, Rating, AT_FORMAT};

type LogResult<T> = Result<T, LogError>;

/// How long a writer waits for another process's transaction.
const BUSY_TIMEOUT: Duration = Duration::from_secs(30);

/// The SQL function computing [`athlete_key`], registered on every connection splashlab opens
/// (used by the migration to version 2, and to match names in a version-1 log opened read-only).
/// The schema itself does not use it, so other SQLite tools can still read and change the file.
const KEY_FUNCTION: &str = "splashlab_athlete_key";

/// Schema migrations: entry k takes the database from version k to k + 1.
pub const MIGRATIONS: &[&str] = &[
    // v1: the attempts. `at` is local time as `YYYY-MM-DDTHH:MM:SS` (sorts as text); athlete
    // names compare without case, so `ana` and `Ana` are the same diver.
    "CREATE TABLE attempt (
        id INTEGER PRIMARY KEY,
        athlete TEXT NOT NULL COLLATE NOCASE CHECK (length(athlete) > 0),
        at TEXT NOT NULL CHECK (at GLOB '[0-9][0-9][0-9][0-9]-[0-9][0-9]-[0-9][0-9]T[0-9][0-9]:[0-9][0-9]:[0-9][0-9]'),
        event TEXT NOT NULL,
        dive TEXT NOT NULL,
        pattern TEXT NOT NULL,
        rating TEXT NOT NULL CHECK (rating IN ('rip', 'small', 'medium', 'large')),
        note TEXT,
        predicted_splash_m REAL,
        solver TEXT,
        solver_version TEXT
    );
    CREATE INDEX attempt_athlete_at ON attempt (athlete, at);",
    // v2: the athlete's match key (Unicode case folding and normalisation: COLLATE NOCASE folds
    // ASCII only, so `Élodie` and `élodie` were two divers), filled in for the existing rows.
    "ALTER TABLE attempt ADD COLUMN athlete_key TEXT NOT NULL DEFAULT '';
    UPDATE attempt SET athlete_key = splashlab_athlete_key(athlete);
    DROP INDEX attempt_athlete_at;
    CREATE INDEX attempt_key_at ON attempt (athlete_key, at);",
    // v3: ids are never reused. Without AUTOINCREMENT SQLite gives a deleted newest row's id to
    // the next insert, so an undone entry's number came back for another attempt. SQLite cannot
    // add AUTOINCREMENT to a table: rebuild it, rows and ids kept (the insert of explicit ids
    // sets the sequence to the largest).
    "CREATE TABLE attempt_v3 (
        id INTEGER PRIMARY KEY AUTOINCREMENT,
        athlete TEXT NOT NULL COLLATE NOCASE CHECK (length(athlete) > 0),
        at TEXT NOT NULL CHECK (at GLOB '[0-9][0-9][0-9][0-9]-[0-9][0-9]-[0-9][0-9]T[0-9][0-9]:[0-9][0-9]:[0-9][0-9]'),
        event TEXT NOT NULL,
        dive TEXT NOT NULL,
        pattern TEXT NOT NULL,
        rating TEXT NOT NULL CHECK (rating IN ('rip', 'small', 'medium', 'large')),
        note TEXT,
        predicted_splash_m REAL,
        solver TEXT,
        solver_version TEXT,
        athlete_key TEXT NOT NULL DEFAULT ''
    );
    INSERT INTO attempt_v3 (id, athlete, at, event, dive, pattern, rating, note,
                            predicted_splash_m, solver, solver_version, athlete_key)
        SELECT id, athlete, at, event, dive, pattern, rating, note,
               predicted_splash_m, solver, solver_version, athlete_key FROM attempt;
    DROP TABLE attempt;
    ALTER TABLE attempt_v3 RENAME TO attempt;
    CREATE INDEX attempt_key_at ON attempt (athlete_key, at);",
];

pub const SCHEMA_VERSION: i64 = MIGRATIONS.len() as i64;

/// The environment variable naming the database (below `--db`, above the default).
pub const DB_ENV: &str = "SPLASHLAB_DB";

/// `log.sqlite3` in the user's data directory.
fn default_path() -> Option<PathBuf> {
    directories::ProjectDirs::from("", "", "splashlab").map(|d| d.data_dir().join("log.sqlite3"))
}

/// `--db`, else `$SPLASHLAB_DB`, else `log.sqlite3` in the user's data directory.
pub fn resolve_path(flag: Option<&Path>) -> LogResult<PathBuf> {
    if let Some(p) = flag {
        return Ok(p.to_path_buf());
    }
    if let Some(p) = std::env::var_os(DB_ENV).filter(|p| !p.is_empty()) {
        return Ok(PathBuf::from(p));
    }
    default_path().ok_or(LogError::NoHome { env: DB_ENV })
}

fn db_error(path: &Path) -> impl Fn(rusqlite::Error) -> LogError + '_ {
    move |e| {
        // A row that does not read back: the error names the attempt (see `attempt_from_row`).
        if let rusqlite::Error::FromSqlConversionFailure(_, _, inner) = &e {
            if let Some(p) = inner.downcast_ref::<StoredRowProblem>() {
                return LogError::BadStoredRow {
                    path: path.to_path_buf(),
                    id: p.id,
                    message: p.message.clone(),
                };
            }
        }
        LogError::Database {
            path: path.to_path_buf(),
            message: e.to_string(),
        }
    }
}

/// Why a stored row cannot be read, carried through rusqlite's error to [`db_error`].
#[derive(Debug, thiserror::Error)]
#[error("attempt #{id}: {message}")]
struct StoredRowProblem {
    id: i64,
    message: String,
}

pub struct Store {
    conn: Connection,
    path: PathBuf,
    /// The schema version of the open database: [`SCHEMA_VERSION`] once opened for writing; a
    /// read-only open may see an older one (it cannot migrate).
    version: i64,
}

const COLUMNS: &str =
    "id, athlete, at, event, dive, pattern, rating, note, predicted_splash_m, solver, solver_version";

fn attempt_from_row(row: &Row<'_>) -> rusqlite::Result<Attempt> {
    let id: i64 = row.get(0)?;
    let bad = |message: String| {
        rusqlite::Error::FromSqlConversionFailure(
            0,
            rusqlite::types::Type::Text,
            Box::new(StoredRowProblem { id, message }),
        )
    };
    let text = |i: usize, name: &str| -> rusqlite::Result<String> {
        row.get::<_, String>(i)
            .map_err(|e| bad(format!("{name} does not read as text: {e}")))
    };
    let opt_text = |i: usize, name: &str| -> rusqlite::Result<Option<String>> {
        row.get::<_, Option<String>>(i)
            .map_err(|e| bad(format!("{name} does not read as text: {e}")))
    };
    let at = text(2, "at")?;
    // Every reader relies on the canonical form (sessions are its first ten characters).
    let canonical = NaiveDateTime::parse_from_str(&at, AT_FORMAT)
        .ok()
        .is_some_and(|t| format_at(&t) == at);
    if !canonical {
        return Err(bad(format!(
            "at '{}' is not a date-time YYYY-MM-DDTHH:MM:SS",
            at.escape_debug()
        )));
    }
    let rating = text(6, "rating")?;
    let rating = rating.parse::<Rating>().map_err(|e| bad(e.message))?;
    Ok(Attempt {
        id,
        athlete: text(1, "athlete")?,
        at,
        event: text(3, "event")?,
        dive: text(4, "dive")?,
        pattern: text(5, "pattern")?,
        rating,
        note: opt_text(7, "note")?,
        predicted_splash_m: match row.get::<_, Option<f64>>(8) {
            Ok(Some(p)) if !(p.is_finite() && p >= 0.0) => {
                return Err(bad(format!(
                    "predicted_splash_m {p} is not a length in metres (a finite number ≥ 0)"
                )))
            }
            Ok(p) => p,
            Err(e) => {
                return Err(bad(format!(
                    "predicted_splash_m does not read as a number: {e}"
                )))
            }
        },
        solver: opt_text(9, "solver")?,
        solver_version: opt_text(10, "solver_version")?,
    })
}

/// The stored columns of an attempt, in the order of the INSERT and UPDATE statements (?1–?11).
fn column_values(a: &NewAttempt) -> [rusqlite::types::Value; 11] {
    use rusqlite::types::Value;
    let text = |s: &str| Value::Text(s.to_string());
    let opt_text = |s: &Option<String>| s.as_deref().map_or(Value::Null, text);
    [
        text(&a.athlete),
        text(&format_at(&a.at)),
        text(a.event.name()),
        text(a.dive.code()),
        text(a.pattern.name()),
        text(a.rating.name()),
        opt_text(&a.note),
        a.predicted_splash_m.map_or(Value::Null, Value::Real),
        opt_text(&a.solver),
        opt_text(&a.solver_version),
        text(&athlete_key(&a.athlete)),
    ]
}

fn insert(tx: &rusqlite::Transaction<'_>, a: &NewAttempt) -> rusqlite::Result<i64> {
    let mut stmt = tx.prepare_cached(
        "INSERT INTO attempt (athlete, at, event, dive, pattern, rating, note, predicted_splash_m,
         solver, solver_version, athlete_key) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11)",
    )?;
    stmt.execute(rusqlite::params_from_iter(column_values(a)))?;
    Ok(tx.last_insert_rowid())
}

/// Registers [`KEY_FUNCTION`] and the busy timeout on a new connection.
fn prepare(conn: &Connection) -> rusqlite::Result<()> {
    conn.busy_timeout(BUSY_TIMEOUT)?;
    conn.create_scalar_function(
        KEY_FUNCTION,
        1,
        FunctionFlags::SQLITE_UTF8 | FunctionFlags::SQLITE_DETERMINISTIC,
        |ctx| Ok(athlete_key(&ctx.get::<String>(0)?)),
    )
}

fn user_version(conn: &Connection) -> rusqlite::Result<i64> {
    conn.query_row("PRAGMA user_version", [], |r| r.get(0))
}

/// Whether the database has tables of its own (a version-0 file with tables is not a log).
fn has_tables(conn: &Connection) -> rusqlite::Result<bool> {
    conn.query_row(
        "SELECT EXISTS (SELECT 1 FROM sqlite_master WHERE type = 'table'
         AND name NOT LIKE 'sqlite_%')",
        [],
        |r| r.get(0),
    )
}

/// Refuses a schema version splashlab cannot read: negative, newer than [`SCHEMA_VERSION`], or
/// 0 with tables (another program's database).
fn check_version(path: &Path, conn: &Connection, v: i64) -> LogResult<()> {
    if v < 0 {
        return Err(LogError::NotALog {
            path: path.to_path_buf(),
            message: format!(
                "schema version {v} is not one splashlab writes (0 to {SCHEMA_VERSION}): the file \
                 is damaged or not a splashlab log"
            ),
        });
    }
    if v > SCHEMA_VERSION {
        return Err(LogError::Database {
            path: path.to_path_buf(),
            message: format!(
                "schema version {v} is newer than this splashlab understands \
                 (up to {SCHEMA_VERSION}); use a newer splashlab"
            ),
        });
    }
    if v == 0 && has_tables(conn).map_err(db_error(path))? {
        return Err(LogError::NotALog {
            path: path.to_path_buf(),
            message: "an SQLite database with tables but no splashlab schema version: not a \
                      splashlab log"
                .into(),
        });
    }
    Ok(())
}

/// The schema version, checked ([`check_version`]), with the version and the tables read in
/// one snapshot (a read transaction): another process's first migration, which creates the
/// tables and sets the version in one transaction, is then seen either wholly or not at all.
/// Read one after the other outside a transaction, a version of 0 read just before that
/// commit and the tables just after it made a fresh log look like another program's database.
fn checked_version(path: &Path, conn: &Connection) -> LogResult<i64> {
    let err = db_error(path);
    let tx = conn.unchecked_transaction().map_err(&err)?;
    let v = user_version(&tx).map_err(&err)?;
    check_version(path, &tx, v)?;
    tx.commit().map_err(&err)?;
    Ok(v)
}

/// A database's directory must exist, except splashlab's own data directory, made on first use:
/// a mistyped `--db typo/dir/log.sqlite3` is an error rather than a new directory tree.
fn ensure_directory(path: &Path) -> LogResult<()> {
    let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) else {
        return Ok(());
    };
    if dir.exists() {
        return Ok(());
    }
    let own = default_path().is_some_and(|d| d == path);
    if !own {
        return Err(LogError::NoDirectory {
            path: path.to_path_buf(),
            dir: dir.to_path_buf(),
        });
    }
    std::fs::create_dir_all(dir).map_err(|e| LogError::Database {
        path: path.to_path_buf(),
        message: format!("cannot create the directory {}: {e}", dir.display()),
    })
}

/// How many times [`Store::read`] reads a log that changes under it before giving up.
const READ_ATTEMPTS: usize = 5;

/// What identifies a database file's content while no connection has it open (no `-wal`, no
/// `-shm`): a change of any of these means a writer checkpointed into it.
#[derive(Debug, PartialEq)]
struct QuietStamp {
    len: u64,
    modified: Option<std::time::SystemTime>,
    #[cfg(unix)]
    inode: (u64, u64),
}

fn side_file(path: &Path, suffix: &str) -> PathBuf {
    let mut s = path.as_os_str().to_os_string();
    s.push(suffix);
    PathBuf::from(s)
}

/// A log is a regular file: a FIFO would block the open, a device or a directory is no log.
fn regular_file(path: &Path, meta: &std::fs::Metadata) -> LogResult<()> {
    if meta.is_file() {
        return Ok(());
    }
    Err(LogError::NotALog {
        path: path.to_path_buf(),
        message: format!("is {}, not a database file", super::csv_io::file_kind(meta)),
    })
}

/// `None` while the log is in use (its `-wal` or `-shm` exists), else its [`QuietStamp`].
fn quiet_stamp(path: &Path) -> LogResult<Option<QuietStamp>> {
    let meta = match std::fs::metadata(path) {
        Ok(m) => m,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
            return Err(LogError::NoLog {
                path: path.to_path_buf(),
                env: DB_ENV,
            })
        }
        Err(e) => {
            return Err(LogError::Database {
                path: path.to_path_buf(),
                message: format!("cannot read it: {e}"),
            })
        }
    };
    regular_file(path, &meta)?;
    if side_file(path, "-wal").exists() || side_file(path, "-shm").exists() {
        return Ok(None);
    }
    Ok(Some(QuietStamp {
        len: meta.len(),
        modified: meta.modified().ok(),
        #[cfg(unix)]
        inode: {
            use std::os::unix::fs::MetadataExt;
            (meta.dev(), meta.ino())
        },
    }))
}

/// How [`Store::read`] opens the log.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum ReadMode {
    /// Read-only, no locks, no `-wal` or `-shm`: for a log nobody has open, checked afterwards.
    Immutable,
    /// Read-only through the WAL, with SQLite's locking.
    Wal,
    /// Read-write but `query_only`, with SQLite's locking: its `-wal` and `-shm` go when it closes.
    Writer,
}

/// Whether this user may write the log file and its directory (where the `-wal` goes).
fn may_write(path: &Path) -> bool {
    #[cfg(unix)]
    {
        use std::os::unix::ffi::OsStrExt;
        let writable = |p: &Path| {
            std::ffi::CString::new(p.as_os_str().as_bytes())
                // SAFETY: `access` reads the NUL-terminated path and nothing else.
                .is_ok_and(|c| unsafe { libc::access(c.as_ptr(), libc::W_OK) } == 0)
        };
        let dir = match path.parent() {
            Some(d) if !d.as_os_str().is_empty() => d,
            _ => Path::new("."),
        };
        writable(path) && writable(dir)
    }
    #[cfg(not(unix))]
    {
        std::fs::metadata(path).is_ok_and(|m| !m.permissions().readonly())
    }
}

/// An SQLite URI for `path` (percent-encoded) with `query`.
fn file_uri(path: &Path, query: &str) -> String {
    #[cfg(unix)]
    let bytes = {
        use std::os::unix::ffi::OsStrExt;
        path.as_os_str().as_bytes().to_vec()
    };
    #[cfg(not(unix))]
    let bytes = path.to_string_lossy().into_owned().into_bytes();
    let mut uri = String::from("file:");
    for b in bytes {
        if b.is_ascii_alphanumeric() || b"-._~/".contains(&b) {
            uri.push(char::from(b));
        } else {
            uri.push_str(&format!("%{b:02X}"));
        }
    }
    uri.push('?');
    uri.push_str(query);
    uri
}

impl Store {
    /// Opens for writing (creating the file if needed; the directory only when it is
    /// splashlab's own data directory) and migrates the database at `path`.
    pub fn open(path: &Path) -> LogResult<Store> {
        ensure_directory(path)?;
        if let Ok(meta) = std::fs::metadata(path) {
            regular_file(path, &meta)?;
        }
        let err = db_error(path);
        let conn = Connection::open(path).map_err(&err)?;
        prepare(&conn).map_err(&err)?;
        // The version first: a database that is refused is left exactly as it was found.
        let v = checked_version(path, &conn)?;
        let mode: String = conn
            .query_row("PRAGMA journal_mode = WAL", [], |r| r.get(0))
            .map_err(&err)?;
        if !mode.eq_ignore_ascii_case("wal") {
            return Err(LogError::Database {
                path: path.to_path_buf(),
                message: format!("cannot switch to write-ahead logging (journal mode is {mode})"),
            });
        }
        conn.pragma_update(None, "synchronous", "FULL")
            .map_err(&err)?;
        let mut store = Store {
            conn,
            path: path.to_path_buf(),
            version: v,
        };
        store.migrate()?;
        store.version = SCHEMA_VERSION;
        Ok(store)
    }

    /// As [`Store::open`], for a change to attempts that must already exist (`log edit`, `log
    /// delete`): a missing log is reported, not created.
    pub fn open_existing(path: &Path) -> LogResult<Store> {
        if !path.exists() {
            return Err(LogError::NoLog {
                path: path.to_path_buf(),
                env: DB_ENV,
            });
        }
        Store::open(path)
    }

    /// Runs `read` on the log at `path` opened read-only, creating nothing and leaving nothing
    /// behind (list, stats, export).
    ///
    /// While another connection has the log open (its `-wal` exists) it is read through the WAL,
    /// read-only, with SQLite's locking. Otherwise the whole log is in the main file, and it is
    /// read as `immutable`: no `-wal` or `-shm` is created, so that none is left owned by a user
    /// the log's owner cannot write over, and so that a log in a read-only directory can be read.
    /// An immutable read takes no lock, so it is checked afterwards: if the file changed or a
    /// writer appeared meanwhile, it is read again. Should writers keep coming and going, the last
    /// attempt reads with SQLite's locking: through a connection that may write (but runs only
    /// queries, and removes its `-wal` and `-shm` when it closes) if this user may write the log
    /// and its directory, else read-only.
    pub fn read<T, E: From<LogError>>(
        path: &Path,
        mut read: impl FnMut(&Store) -> Result<T, E>,
    ) -> Result<T, E> {
        for attempt in 0..READ_ATTEMPTS {
            let before = quiet_stamp(path)?;
            let mode = match &before {
                None => ReadMode::Wal,
                Some(_) if attempt + 1 < READ_ATTEMPTS => ReadMode::Immutable,
                Some(_) if may_write(path) => ReadMode::Writer,
                Some(_) => ReadMode::Wal,
            };
            let store = Store::open_read_only(path, mode)?;
            let result = read(&store);
            drop(store);
            if mode != ReadMode::Immutable || quiet_stamp(path)?.as_ref() == before.as_ref() {
                return result;
            }
            // A writer came meanwhile: let it finish.
            std::thread::sleep(Duration::from_millis(5 << attempt));
        }
        // Not reached: the last attempt does not read as immutable.
        Err(LogError::Database {
            path: path.to_path_buf(),
            message: "the log kept changing while it was read; try again".into(),
        }
        .into())
    }

    fn open_read_only(path: &Path, mode: ReadMode) -> LogResult<Store> {
        let err = db_error(path);
        let (query, flags) = match mode {
            ReadMode::Immutable => ("mode=ro&immutable=1", OpenFlags::SQLITE_OPEN_READ_ONLY),
            ReadMode::Wal => ("mode=ro", OpenFlags::SQLITE_OPEN_READ_ONLY),
            ReadMode::Writer => ("mode=rw", OpenFlags::SQLITE_OPEN_READ_WRITE),
        };
        let flags = flags | OpenFlags::SQLITE_OPEN_URI | OpenFlags::SQLITE_OPEN_NO_MUTEX;
        let conn = Connection::open_with_flags(file_uri(path, query), flags).map_err(&err)?;
        prepare(&conn).map_err(&err)?;
        if mode == ReadMode::Writer {
            conn.pragma_update(None, "query_only", true).map_err(&err)?;
        }
        let v = checked_version(path, &conn)?;
        if v == 0 {
            // An empty file (or a database without the table): nothing was ever logged.
            return Err(LogError::NoLog {
                path: path.to_path_buf(),
                env: DB_ENV,
            });
        }
        Ok(Store {
            conn,
            path: path.to_path_buf(),
            version: v,
        })
    }

    pub fn path(&self) -> &Path {
        &self.path
    }

    /// The column (or, in a version-1 log read without migrating, the expression) that holds
    /// the athlete's match key.
    fn key_column(&self) -> &'static str {
        if self.version >= 2 {
            "athlete_key"
        } else {
            "splashlab_athlete_key(athlete)"
        }
    }

    fn migrate(&mut self) -> LogResult<()> {
        let err = db_error(&self.path);
        let v = user_version(&self.conn).map_err(&err)?;
        if v == SCHEMA_VERSION {
            return Ok(());
        }
        // Checked in the write transaction below (outside it, the version and the tables
        // could be read on either side of another process's migration).
        let tx = self
            .conn
            .transaction_with_behavior(TransactionBehavior::Immediate)
            .map_err(&err)?;
        // Another process may have migrated (or changed the version) while this one waited.
        let v = user_version(&tx).map_err(&err)?;
        if v != SCHEMA_VERSION {
            check_version(&self.path, &tx, v)?;
            let from = usize::try_from(v).unwrap_or(0);
            for m in MIGRATIONS.get(from..).unwrap_or_default() {
                tx.execute_batch(m).map_err(&err)?;
            }
            tx.pragma_update(None, "user_version", SCHEMA_VERSION)
                .map_err(&err)?;
        }
        tx.commit().map_err(&err)
    }

    pub fn schema_version(&self) -> LogResult<i64> {
        user_version(&self.conn).map_err(db_error(&self.path))
    }

    /// Adds one attempt; returns its id.
    pub fn add(&mut self, a: &NewAttempt) -> LogResult<i64> {
        let path = self.path.clone();
        let err = db_error(&path);
        let tx = self
            .conn
            .transaction_with_behavior(TransactionBehavior::Immediate)
            .map_err(&err)?;
        let id = insert(&tx, a).map_err(&err)?;
        tx.commit().map_err(&err)?;
        Ok(id)
    }

    /// Adds all of `rows` in one transaction: all or none.
    pub fn add_all(&mut self, rows: &[NewAttempt]) -> LogResult<usize> {
        let path = self.path.clone();
        let err = db_error(&path);
        let tx = self
            .conn
            .transaction_with_behavior(TransactionBehavior::Immediate)
            .map_err(&err)?;
        for a in rows {
            insert(&tx, a).map_err(&err)?;
        }
        tx.commit().map_err(&err)?;
        Ok(rows.len())
    }

    pub fn get(&self, id: i64) -> LogResult<Option<Attempt>> {
        self.conn
            .query_row(
                &format!("SELECT {COLUMNS} FROM attempt WHERE id = ?1"),
                [id],
                attempt_from_row,
            )
            .optional()
            .map_err(db_error(&self.path))
    }

    /// Replaces attempt `id`; false when there is none.
    pub fn update(&mut self, id: i64, a: &NewAttempt) -> LogResult<bool> {
        let path = self.path.clone();
        let err = db_error(&path);
        let tx = self
            .conn
            .transaction_with_behavior(TransactionBehavior::Immediate)
            .map_err(&err)?;
        let n = tx
            .execute(
                "UPDATE attempt SET athlete = ?1, at = ?2, event = ?3, dive = ?4, pattern = ?5,
                 rating = ?6, note = ?7, predicted_splash_m = ?8, solver = ?9,
                 solver_version = ?10, athlete_key = ?11 WHERE id = ?12",
                rusqlite::params_from_iter(
                    column_values(a)
                        .into_iter()
                        .chain([rusqlite::types::Value::Integer(id)]),
                ),
            )
            .map_err(&err)?;
        tx.commit().map_err(&err)?;
        Ok(n == 1)
    }

    /// Deletes attempt `id`; false when there is none.
    pub fn delete(&mut self, id: i64) -> LogResult<bool> {
        let path = self.path.clone();
        let err = db_error(&path);
        let tx = self
            .conn
            .transaction_with_behavior(TransactionBehavior::Immediate)
            .map_err(&err)?;
        let n = tx
            .execute("DELETE FROM attempt WHERE id = ?1", [id])
            .map_err(&err)?;
        tx.commit().map_err(&err)?;
        Ok(n == 1)
    }

    /// Attempts in time order (then id), optionally of one athlete (matched by [`athlete_key`])
    /// and from a time on.
    pub fn list(
        &self,
        athlete: Option<&str>,
        since: Option<&NaiveDateTime>,
    ) -> LogResult<Vec<Attempt>> {
        let err = db_error(&self.path);
        let since = since.map(format_at);
        let key = athlete.map(athlete_key);
        let mut stmt = self
            .conn
            .prepare(&format!(
                "SELECT {COLUMNS} FROM attempt
                 WHERE (?1 IS NULL OR {} = ?1) AND (?2 IS NULL OR at >= ?2)
                 ORDER BY at, id",
                self.key_column()
            ))
            .map_err(&err)?;
        let rows = stmt
            .query_map(params![key, since], attempt_from_row)
            .map_err(&err)?;
        rows.collect::<Result<Vec<_>, _>>().map_err(&err)
    }

    /// The athletes in the log (one per match key), as first written, sorted by key.
    pub fn athletes(&self) -> LogResult<Vec<String>> {
        let err = db_error(&self.path);
        let key = self.key_column();
        let mut stmt = self
            .conn
            .prepare(&format!(
                "SELECT athlete FROM attempt WHERE id IN
                 (SELECT min(id) FROM attempt GROUP BY {key}) ORDER BY {key}, id"
            ))
            .map_err(&err)?;
        let rows = stmt.query_map([], |r| r.get(0)).map_err(&err)?;
        rows.collect::<Result<Vec<_>, _>>().map_err(&err)
    }

    /// `PRAGMA integrity_check`: "ok" for a sound database.
    pub fn integrity_check(&self) -> LogResult<String> {
        self.conn
            .query_row("PRAGMA integrity_check", [], |r| r.get(0))
            .map_err(db_error(&self.path))
    }
}
