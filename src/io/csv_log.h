// A CSV log with named columns, written one whole row per write() call, so that a run killed at
// any moment leaves a valid file whose last line is a complete row. A write that fails part-way
// (a full disk) is cut back to the last whole row before the error is thrown.
#pragma once
#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace pmvs {

class CsvLog {
 public:
  // A column group: size 1 is one column "name"; size k > 1 expands to name_0 .. name_{k-1}.
  struct Column {
    std::string name;
    int size = 1;
  };

  // Creates (truncates) the file and writes the header. Throws InputError naming the file, also
  // when it is a symbolic link or not a plain file (OpenOutputFile, io/atomic_file.h). An empty
  // path writes no file: the rows are only kept in memory (KeepRows).
  CsvLog(const std::string& path, const std::vector<Column>& columns);
  ~CsvLog();
  CsvLog(const CsvLog&) = delete;
  CsvLog& operator=(const CsvLog&) = delete;

  // Cells of the current row, in column order. Numbers use the shortest text that reads back
  // to the same double (std::to_chars), so logs are byte-identical across runs; NaN is "nan".
  CsvLog& Add(double value);
  CsvLog& Add(std::int64_t value);
  CsvLog& Add(int value) { return Add(static_cast<std::int64_t>(value)); }
  CsvLog& Add(const Eigen::VectorXd& values);
  CsvLog& Add(const std::string& text);  // quoted when it holds a comma, quote or newline
  CsvLog& Add(const char* text) { return Add(std::string(text)); }
  // Writes the row. Throws std::logic_error if the cell count differs from the header's, and
  // InputError naming the file if the write fails.
  void EndRow();

  // fsync: the rows so far survive a crash of the machine, not only of the process.
  void Flush();
  void Close();

  // The rows, also kept in memory from KeepRows() on (called before the first row): a column of
  // numbers as doubles, or of text (law_status, phase) as written. For pmvs.run's log arrays.
  struct TableColumn {
    std::string name;
    bool text = false;
    std::vector<double> numbers;
    std::vector<std::string> texts;
  };
  void KeepRows();
  const std::vector<TableColumn>& table() const { return table_; }

  const std::vector<std::string>& header() const { return header_; }
  const std::string& path() const { return path_; }
  std::int64_t rows() const { return rows_; }

 private:
  void Cell(const std::string& text);
  void Write(const std::string& line);

  std::string path_;
  int fd_ = -1;
  bool memory_ = false, closed_ = false;  // memory_: no file (an empty path)
  std::vector<std::string> header_;
  std::string row_;
  int cells_ = 0;
  std::int64_t rows_ = 0;
  std::size_t bytes_ = 0;  // file size after the last whole line
  bool keep_ = false;
  std::vector<TableColumn> table_;
  void Keep(double value);
  void Keep(const std::string& text);
};

}  // namespace pmvs
