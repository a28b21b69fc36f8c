#include "io/csv_log.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "core/error.h"
#include "io/atomic_file.h"

namespace pmvs {
namespace {

std::string FormatDouble(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[32];
  auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

bool NeedsQuotes(const std::string& s) { return s.find_first_of(",\"\n\r") != std::string::npos; }

}  // namespace

CsvLog::CsvLog(const std::string& path, const std::vector<Column>& columns) : path_(path) {
  for (const Column& c : columns) {
    if (c.name.empty() || NeedsQuotes(c.name) || c.size < 1) {
      throw std::logic_error("CsvLog: bad column \"" + c.name + "\"");
    }
    if (c.size == 1) {
      header_.push_back(c.name);
    } else {
      for (int i = 0; i < c.size; ++i) header_.push_back(c.name + "_" + std::to_string(i));
    }
  }
  memory_ = path.empty();
  if (!memory_) {
    fd_ = OpenOutputFile(path, O_APPEND, /*truncate=*/true, "log");  // no link (io/atomic_file.h)
  }
  std::string line;
  for (std::size_t i = 0; i < header_.size(); ++i) line += (i ? "," : "") + header_[i];
  Write(line + "\n");
}

CsvLog::~CsvLog() {
  if (fd_ >= 0) ::close(fd_);
}

void CsvLog::Cell(const std::string& text) {
  if (cells_ > 0) row_ += ',';
  row_ += text;
  ++cells_;
}

void CsvLog::KeepRows() {
  keep_ = true;
  table_.clear();
  for (const std::string& name : header_) table_.push_back(TableColumn{name, false, {}, {}});
}

void CsvLog::Keep(double value) {
  if (keep_ && cells_ < static_cast<int>(table_.size())) table_[cells_].numbers.push_back(value);
}

void CsvLog::Keep(const std::string& text) {
  if (!keep_ || cells_ >= static_cast<int>(table_.size())) return;
  table_[cells_].text = true;
  table_[cells_].texts.push_back(text);
}

CsvLog& CsvLog::Add(double value) {
  Keep(value);
  Cell(FormatDouble(value));
  return *this;
}

CsvLog& CsvLog::Add(std::int64_t value) {
  Keep(static_cast<double>(value));
  Cell(std::to_string(value));
  return *this;
}

CsvLog& CsvLog::Add(const Eigen::VectorXd& values) {
  for (int i = 0; i < values.size(); ++i) Keep(values[i]), Cell(FormatDouble(values[i]));
  return *this;
}

CsvLog& CsvLog::Add(const std::string& text) {
  Keep(text);
  if (!NeedsQuotes(text)) {
    Cell(text);
    return *this;
  }
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  Cell(quoted + "\"");
  return *this;
}

void CsvLog::EndRow() {
  if (cells_ != static_cast<int>(header_.size())) {
    std::string msg = path_ + ": row has " + std::to_string(cells_) + " cells, the header " +
                      std::to_string(header_.size());
    row_.clear();
    cells_ = 0;
    throw std::logic_error(msg);
  }
  row_ += '\n';
  std::string line;
  line.swap(row_);
  cells_ = 0;
  Write(line);
  ++rows_;
}

void CsvLog::Write(const std::string& line) {
  if (memory_) {
    if (closed_) throw std::logic_error("the in-memory log is closed");
    bytes_ += line.size();
    return;
  }
  if (fd_ < 0) throw std::logic_error(path_ + ": log is closed");
  // A full disk can take part of a line (a short write) and refuse the rest: cut the file back
  // to its last whole row before reporting, so the log stays valid (README, "log.csv").
  std::size_t done = 0;
  while (done < line.size()) {
    ssize_t n = ::write(fd_, line.data() + done, line.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const int err = errno;
      const bool cut = ::ftruncate(fd_, static_cast<off_t>(bytes_)) == 0;
      throw InputError(path_ + ": cannot write log: " + std::strerror(err) +
                       (cut ? " (kept the " + std::to_string(rows_) + " whole rows written)"
                            : std::string(" (and cannot cut the partial row: ") +
                                  std::strerror(errno) + ")"));
    }
    done += static_cast<std::size_t>(n);
  }
  bytes_ += line.size();
}

void CsvLog::Flush() {
  if (fd_ >= 0) ::fsync(fd_);
}

void CsvLog::Close() {
  closed_ = true;
  if (fd_ < 0) return;
  ::fsync(fd_);
  ::close(fd_);
  fd_ = -1;
}

}  // namespace pmvs
