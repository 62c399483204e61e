#pragma once
/// @file csv_writer.hpp
/// @brief Output files that appear whole or not at all, and a fast CSV writer
/// with full double precision. Shared by every `coopdyn` subcommand.
///
/// AtomicFile writes into a temporary file next to the target and renames it
/// over the target on commit(); if commit() is never reached (an error, an
/// exception), the destructor removes the temporary file, so no partial
/// output is ever left behind under the target's name.

#include <cstdio>
#include <initializer_list>
#include <string>
#include <vector>

#include "coopdyn/core/errors.hpp"
#include "coopdyn/core/format.hpp"

namespace coopdyn::cli {

/// An output file could not be created, written or renamed. The message
/// names the path and the system's reason.
class OutputError : public coopdyn::Error {
 public:
  using coopdyn::Error::Error;
};

using coopdyn::appendDouble;
using coopdyn::formatDouble;

/// A file written through a temporary sibling and renamed into place.
class AtomicFile {
 public:
  /// Creates the temporary file "<path>.tmp.XXXXXX" in the target's
  /// directory. Throws OutputError if it cannot (missing directory, no
  /// permission).
  explicit AtomicFile(std::string path);
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  /// Removes the temporary file unless commit() succeeded.
  ~AtomicFile();

  /// Appends bytes. Throws OutputError on a write error.
  void write(const char* data, std::size_t size);
  void write(const std::string& s) { write(s.data(), s.size()); }

  /// Flushes, closes and renames the temporary file to the target. Throws
  /// OutputError on failure (and the temporary file is removed).
  void commit();

  const std::string& path() const { return path_; }

 private:
  [[noreturn]] void fail(const std::string& what);
  std::string path_;
  std::string tmp_;
  std::FILE* file_ = nullptr;
  bool committed_ = false;
};

/// A CSV file: one header row, then rows of doubles in "%.17g", written
/// through an AtomicFile and an in-memory buffer.
///
///     CsvWriter csv("out.csv", {"t", "x"});
///     csv.row({0.0, 1.0});
///     csv.commit();  // only now does out.csv appear
class CsvWriter {
 public:
  /// Throws OutputError if the file cannot be created.
  CsvWriter(const std::string& path, const std::vector<std::string>& columns);

  /// Number of columns of the header.
  std::size_t columns() const { return columns_; }

  /// Appends one value to the current row.
  void add(double x) {
    if (inRow_ > 0) buffer_.push_back(',');
    appendDouble(buffer_, x);
    ++inRow_;
  }
  /// Ends the current row; throws std::logic_error if it has the wrong number of values.
  void endRow();
  /// add() each value, then endRow().
  void row(std::initializer_list<double> values) {
    for (double x : values) add(x);
    endRow();
  }

  /// Writes what is buffered and renames the file into place.
  void commit();

 private:
  void flush();
  AtomicFile file_;
  std::string buffer_;
  std::size_t columns_ = 0;
  std::size_t inRow_ = 0;
};

}  // namespace coopdyn::cli
