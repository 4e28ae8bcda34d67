#include "core/project/ProjectFile.h"

#include "core/labels/LabelHistory.h"
#include "core/project/EditEncoding.h"
#include "core/util/Error.h"
#include "core/util/Hash.h"

#include <fcntl.h>
#include <sqlite3.h>
#include <unistd.h>

namespace trestle
{
namespace
{
constexpr int kApplicationId = 0x54525354; // "TRST"

class Statement
{
public:
  Statement(sqlite3* db, const char* sql)
    : db_(db)
  {
    if (sqlite3_prepare_v2(db, sql, -1, &stmt_, nullptr) != SQLITE_OK)
      throw Error(std::string("project file: ") + sqlite3_errmsg(db));
  }
  ~Statement() { sqlite3_finalize(stmt_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  Statement& bind(int i, std::int64_t v)
  {
    sqlite3_bind_int64(stmt_, i, v);
    return *this;
  }
  Statement& bind(int i, const std::string& v)
  {
    sqlite3_bind_text(stmt_, i, v.data(), static_cast<int>(v.size()), SQLITE_TRANSIENT);
    return *this;
  }
  Statement& bindBlob(int i, const void* data, std::size_t size)
  {
    sqlite3_bind_blob64(stmt_, i, size ? data : "", size, SQLITE_STATIC);
    return *this;
  }
  /// Steps once; true while a row is available.
  bool step()
  {
    const int rc = sqlite3_step(stmt_);
    if (rc == SQLITE_ROW)
      return true;
    if (rc == SQLITE_DONE)
      return false;
    throw Error(std::string("project file: ") + sqlite3_errmsg(db_));
  }
  sqlite3_stmt* handle() const { return stmt_; }
  std::int64_t integer(int col) const { return sqlite3_column_int64(stmt_, col); }
  std::string text(int col) const
  {
    const auto* p = sqlite3_column_text(stmt_, col);
    return p ? std::string(reinterpret_cast<const char*>(p)) : std::string();
  }
  std::vector<std::uint8_t> blob(int col) const
  {
    const auto* p = static_cast<const std::uint8_t*>(sqlite3_column_blob(stmt_, col));
    const int n = sqlite3_column_bytes(stmt_, col);
    return p ? std::vector<std::uint8_t>(p, p + n) : std::vector<std::uint8_t>();
  }

private:
  sqlite3* db_;
  sqlite3_stmt* stmt_ = nullptr;
};

void exec(sqlite3* db, const char* sql)
{
  char* err = nullptr;
  if (sqlite3_exec(db, sql, nullptr, nullptr, &err) != SQLITE_OK)
  {
    std::string m = err ? err : "unknown error";
    sqlite3_free(err);
    throw Error("project file: " + m);
  }
}

std::int64_t pragmaInt(sqlite3* db, const char* pragma)
{
  Statement s(db, pragma);
  return s.step() ? s.integer(0) : 0;
}

/// Runs f inside one transaction; rolls back on any exception.
template <class F>
void transaction(sqlite3* db, F&& f)
{
  exec(db, "BEGIN IMMEDIATE");
  try
  {
    f();
    exec(db, "COMMIT");
  }
  catch (...)
  {
    sqlite3_exec(db, "ROLLBACK", nullptr, nullptr, nullptr);
    throw;
  }
}

void configure(sqlite3* db)
{
  sqlite3_busy_timeout(db, 2000);
  exec(db, "PRAGMA journal_mode=WAL");
  // FULL: a commit is fsynced before it returns, so "committed" means on disk, not just in the
  // page cache.
  exec(db, "PRAGMA synchronous=FULL");
}
} // namespace

CloudReference referenceCloud(const std::filesystem::path& file, std::uint64_t pointCount)
{
  CloudReference r;
  std::error_code ec;
  r.path = std::filesystem::absolute(file, ec);
  r.fileSize = std::filesystem::file_size(file, ec);
  if (ec)
    throw FileError(file, "cannot be read: " + ec.message());
  r.checksum = fileChecksum(file);
  r.pointCount = pointCount;
  return r;
}

CloudStatus checkCloud(const CloudReference& reference)
{
  std::error_code ec;
  if (!std::filesystem::is_regular_file(reference.path, ec))
    return CloudStatus::Missing;
  if (std::filesystem::file_size(reference.path, ec) != reference.fileSize || ec)
    return CloudStatus::Changed;
  try
  {
    return fileChecksum(reference.path) == reference.checksum ? CloudStatus::Unchanged
                                                              : CloudStatus::Changed;
  }
  catch (const Error&)
  {
    return CloudStatus::Missing;
  }
}

struct ProjectFile::Impl
{
  std::filesystem::path path;
  sqlite3* db = nullptr;
  CloudReference cloud;

  ~Impl()
  {
    if (db)
      sqlite3_close_v2(db);
  }

  std::optional<std::string> meta(const std::string& key) const
  {
    Statement s(db, "SELECT value FROM meta WHERE key = ?1");
    s.bind(1, key);
    if (s.step())
      return s.text(0);
    return std::nullopt;
  }
  void setMeta(const std::string& key, const std::string& value)
  {
    Statement s(db, "INSERT INTO meta(key, value) VALUES(?1, ?2) "
                    "ON CONFLICT(key) DO UPDATE SET value = excluded.value");
    s.bind(1, key).bind(2, value);
    s.step();
  }
  void writeCloud()
  {
    setMeta("cloud.path", cloud.path.string());
    setMeta("cloud.size", std::to_string(cloud.fileSize));
    setMeta("cloud.checksum", cloud.checksum);
    setMeta("cloud.points", std::to_string(cloud.pointCount));
  }
  void readCloud()
  {
    cloud.path = meta("cloud.path").value_or("");
    cloud.fileSize = std::stoull(meta("cloud.size").value_or("0"));
    cloud.checksum = meta("cloud.checksum").value_or("");
    cloud.pointCount = std::stoull(meta("cloud.points").value_or("0"));
  }
};

ProjectFile::ProjectFile(std::unique_ptr<Impl> impl)
  : impl_(std::move(impl))
{
}
ProjectFile::ProjectFile(ProjectFile&&) noexcept = default;
ProjectFile& ProjectFile::operator=(ProjectFile&&) noexcept = default;
ProjectFile::~ProjectFile() = default;

ProjectFile ProjectFile::create(const std::filesystem::path& file, const CloudReference& cloud)
{
  std::error_code ec;
  if (std::filesystem::exists(file, ec))
    throw FileError(file, "already exists");
  auto impl = std::make_unique<Impl>();
  impl->path = file;
  impl->cloud = cloud;
  if (sqlite3_open_v2(file.c_str(), &impl->db, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE,
        nullptr) != SQLITE_OK)
  {
    std::string why = impl->db ? sqlite3_errmsg(impl->db) : "out of memory";
    throw FileError(file, "cannot create the project: " + why);
  }
  try
  {
    configure(impl->db);
    transaction(impl->db, [&] {
      exec(impl->db, ("PRAGMA application_id=" + std::to_string(kApplicationId)).c_str());
      exec(impl->db, ("PRAGMA user_version=" + std::to_string(kFormatVersion)).c_str());
      exec(impl->db, "CREATE TABLE meta(key TEXT PRIMARY KEY, value TEXT NOT NULL)");
      exec(impl->db, "CREATE TABLE blobs(name TEXT PRIMARY KEY, size INTEGER NOT NULL, "
                     "checksum TEXT NOT NULL, data BLOB NOT NULL)");
      exec(impl->db, "CREATE TABLE edits(id INTEGER PRIMARY KEY, new_class INTEGER NOT NULL, "
                     "level INTEGER NOT NULL, applied INTEGER NOT NULL, "
                     "point_count INTEGER NOT NULL, points BLOB NOT NULL, previous BLOB NOT NULL, "
                     "created TEXT NOT NULL DEFAULT CURRENT_TIMESTAMP)");
      impl->setMeta("format", "trestle-project");
      impl->writeCloud();
    });
  }
  catch (const Error& e)
  {
    impl.reset();
    std::filesystem::remove(file, ec);
    throw FileError(file, e.what());
  }
  return ProjectFile(std::move(impl));
}

ProjectFile ProjectFile::open(const std::filesystem::path& file)
{
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec))
    throw FileError(file, "no such project file");
  auto impl = std::make_unique<Impl>();
  impl->path = file;
  if (sqlite3_open_v2(file.c_str(), &impl->db, SQLITE_OPEN_READWRITE, nullptr) != SQLITE_OK)
    throw FileError(file, "cannot be opened for writing (read-only?)");
  try
  {
    if (pragmaInt(impl->db, "PRAGMA application_id") != kApplicationId)
      throw Error("is not a Trestle project");
    const auto version = pragmaInt(impl->db, "PRAGMA user_version");
    if (version > kFormatVersion)
      throw Error("was written by a newer Trestle (project format " + std::to_string(version) +
        "); this version reads format " + std::to_string(kFormatVersion) + " and older");
    configure(impl->db);
    impl->readCloud();
  }
  catch (const Error& e)
  {
    const std::string what = e.what();
    // SQLite says "file is not a database" for foreign files; say it our way.
    if (what.find("not a database") != std::string::npos)
      throw FileError(file, "is not a Trestle project (or it is corrupted)");
    throw FileError(file, what.rfind("project file: ", 0) == 0 ? what.substr(14) : what);
  }
  return ProjectFile(std::move(impl));
}

const std::filesystem::path& ProjectFile::path() const noexcept
{
  return impl_->path;
}

const CloudReference& ProjectFile::cloud() const noexcept
{
  return impl_->cloud;
}

void ProjectFile::setCloud(const CloudReference& cloud)
{
  transaction(impl_->db, [&] {
    impl_->cloud = cloud;
    impl_->writeCloud();
  });
}

std::optional<std::string> ProjectFile::metadata(const std::string& key) const
{
  return impl_->meta(key);
}

void ProjectFile::setMetadata(const std::string& key, const std::string& value)
{
  impl_->setMeta(key, value);
}

void ProjectFile::storeBlob(const std::string& name, const void* data, std::size_t size)
{
  Statement s(impl_->db,
    "INSERT INTO blobs(name, size, checksum, data) VALUES(?1, ?2, ?3, ?4) "
    "ON CONFLICT(name) DO UPDATE SET size = excluded.size, checksum = excluded.checksum, "
    "data = excluded.data");
  s.bind(1, name)
    .bind(2, static_cast<std::int64_t>(size))
    .bind(3, toHex(hashBytes(data, size)))
    .bindBlob(4, data, size);
  s.step();
}

std::optional<std::vector<std::uint8_t>> ProjectFile::loadBlob(const std::string& name) const
{
  Statement s(impl_->db, "SELECT size, checksum, data FROM blobs WHERE name = ?1");
  s.bind(1, name);
  if (!s.step())
    return std::nullopt;
  std::vector<std::uint8_t> data = s.blob(2);
  if (static_cast<std::int64_t>(data.size()) != s.integer(0) ||
    toHex(hashBytes(data.data(), data.size())) != s.text(1))
    throw FileError(impl_->path, "the stored '" + name + "' is corrupted (checksum mismatch)");
  return data;
}

void ProjectFile::recordApplied(const LabelEdit& edit)
{
  const auto points = encodePointIndices(edit.points);
  const auto previous = encodeClassRuns(edit.previous);
  transaction(impl_->db, [&] {
    exec(impl_->db, "DELETE FROM edits WHERE applied = 0");
    Statement s(impl_->db, "INSERT INTO edits(id, new_class, level, applied, point_count, points, "
                           "previous) VALUES(?1, ?2, ?3, 1, ?4, ?5, ?6)");
    s.bind(1, static_cast<std::int64_t>(edit.id))
      .bind(2, edit.newClass)
      .bind(3, edit.level)
      .bind(4, static_cast<std::int64_t>(edit.points.size()))
      .bindBlob(5, points.data(), points.size())
      .bindBlob(6, previous.data(), previous.size());
    s.step();
  });
}

void ProjectFile::writeHistory(const std::vector<LabelEdit>& edits, std::size_t applied)
{
  transaction(impl_->db, [&] {
    exec(impl_->db, "DELETE FROM edits");
    Statement s(impl_->db, "INSERT INTO edits(id, new_class, level, applied, point_count, points, "
                           "previous) VALUES(?1, ?2, ?3, ?4, ?5, ?6, ?7)");
    for (std::size_t i = 0; i < edits.size(); ++i)
    {
      const LabelEdit& edit = edits[i];
      const auto points = encodePointIndices(edit.points);
      const auto previous = encodeClassRuns(edit.previous);
      sqlite3_reset(s.handle());
      s.bind(1, static_cast<std::int64_t>(edit.id))
        .bind(2, edit.newClass)
        .bind(3, edit.level)
        .bind(4, i < applied ? 1 : 0)
        .bind(5, static_cast<std::int64_t>(edit.points.size()))
        .bindBlob(6, points.data(), points.size())
        .bindBlob(7, previous.data(), previous.size());
      s.step();
    }
  });
}

void ProjectFile::recordUndone(std::uint64_t id)
{
  Statement s(impl_->db, "UPDATE edits SET applied = 0 WHERE id = ?1");
  s.bind(1, static_cast<std::int64_t>(id));
  s.step();
}

void ProjectFile::recordRedone(std::uint64_t id)
{
  Statement s(impl_->db, "UPDATE edits SET applied = 1 WHERE id = ?1");
  s.bind(1, static_cast<std::int64_t>(id));
  s.step();
}

std::pair<std::vector<LabelEdit>, std::size_t> ProjectFile::loadHistory() const
{
  std::vector<LabelEdit> edits;
  std::size_t applied = 0;
  bool sawUndone = false;
  Statement s(impl_->db,
    "SELECT id, new_class, level, applied, point_count, points, previous FROM edits ORDER BY id");
  while (s.step())
  {
    LabelEdit e;
    e.id = static_cast<std::uint64_t>(s.integer(0));
    e.newClass = static_cast<std::uint8_t>(s.integer(1));
    e.level = static_cast<int>(s.integer(2));
    const bool isApplied = s.integer(3) != 0;
    const auto pointBytes = s.blob(5);
    const auto previousBytes = s.blob(6);
    try
    {
      e.points = decodePointIndices(pointBytes.data(), pointBytes.size());
      e.previous = decodeClassRuns(previousBytes.data(), previousBytes.size());
    }
    catch (const Error& err)
    {
      throw FileError(impl_->path, std::string(err.what()) + " (edit " + std::to_string(e.id) + ")");
    }
    if (e.points.size() != e.previous.size() ||
      static_cast<std::int64_t>(e.points.size()) != s.integer(4))
      throw FileError(impl_->path, "edit " + std::to_string(e.id) + " is inconsistent");
    // Applied edits form a prefix: undo always reverts the latest one.
    if (isApplied && sawUndone)
      throw FileError(impl_->path, "the edit journal is out of order");
    sawUndone = sawUndone || !isApplied;
    applied += isApplied;
    edits.push_back(std::move(e));
  }
  return { std::move(edits), applied };
}

void ProjectFile::attach(LabelHistory& history)
{
  history.setObserver([this](LabelHistory::Event event, const LabelEdit& edit) {
    switch (event)
    {
      case LabelHistory::Event::Applied:
        recordApplied(edit);
        break;
      case LabelHistory::Event::Undone:
        recordUndone(edit.id);
        break;
      case LabelHistory::Event::Redone:
        recordRedone(edit.id);
        break;
    }
  });
}

void ProjectFile::saveCopyAs(const std::filesystem::path& target) const
{
  std::filesystem::path tmp = target;
  tmp += ".tmp-" + std::to_string(::getpid());
  std::error_code ec;
  std::filesystem::remove(tmp, ec);
  sqlite3* out = nullptr;
  auto fail = [&](const std::string& why) {
    if (out)
      sqlite3_close_v2(out);
    std::filesystem::remove(tmp, ec);
    throw FileError(target, "the project was not saved: " + why);
  };
  if (sqlite3_open_v2(tmp.c_str(), &out, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr) !=
    SQLITE_OK)
    fail(out ? sqlite3_errmsg(out) : "cannot create a file there");
  sqlite3_backup* backup = sqlite3_backup_init(out, "main", impl_->db, "main");
  if (!backup)
    fail(sqlite3_errmsg(out));
  const int rc = sqlite3_backup_step(backup, -1);
  sqlite3_backup_finish(backup);
  if (rc != SQLITE_DONE)
    fail(rc == SQLITE_FULL ? "the disk is full" : sqlite3_errstr(rc));
  // Fold the WAL into the copy so it is one self-contained file.
  if (sqlite3_exec(out, "PRAGMA journal_mode=DELETE", nullptr, nullptr, nullptr) != SQLITE_OK)
    fail(sqlite3_errmsg(out));
  sqlite3_close_v2(out);
  out = nullptr;
  const int fd = ::open(tmp.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0 || ::fsync(fd) != 0)
  {
    if (fd >= 0)
      ::close(fd);
    fail("cannot flush the copy to disk");
  }
  ::close(fd);
  std::filesystem::rename(tmp, target, ec);
  if (ec)
    fail(ec.message());
}

void replayHistory(std::uint8_t* labels, std::size_t size, const std::vector<LabelEdit>& edits,
  std::size_t applied)
{
  for (std::size_t i = 0; i < applied && i < edits.size(); ++i)
    for (std::uint32_t p : edits[i].points)
      if (p < size)
        labels[p] = edits[i].newClass;
}

} // namespace trestle
