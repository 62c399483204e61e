#include "csv_writer.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <system_error>

namespace coopdyn::cli {

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)) {
  if (path_.empty()) throw OutputError("output file: empty path");
  std::string tmpl = path_ + ".tmp.XXXXXX";
  const int fd = ::mkstemp(tmpl.data());
  if (fd < 0) {
    throw OutputError("cannot write output file '" + path_ + "': " + std::strerror(errno));
  }
  tmp_ = tmpl;
  // mkstemp creates the file 0600; give it the usual permissions of a new file.
  const mode_t mask = ::umask(0);
  ::umask(mask);
  (void)::fchmod(fd, 0666 & ~mask);
  file_ = ::fdopen(fd, "wb");
  if (file_ == nullptr) {
    ::close(fd);
    fail("cannot open");
  }
}

AtomicFile::~AtomicFile() {
  if (file_ != nullptr) std::fclose(file_);
  if (!committed_ && !tmp_.empty()) std::remove(tmp_.c_str());
}

void AtomicFile::fail(const std::string& what) {
  const std::string reason = std::strerror(errno);
  if (file_ != nullptr) {
    std::fclose(file_);
    file_ = nullptr;
  }
  std::remove(tmp_.c_str());
  tmp_.clear();
  throw OutputError(what + " output file '" + path_ + "': " + reason);
}

void AtomicFile::write(const char* data, std::size_t size) {
  if (file_ == nullptr) throw OutputError("output file '" + path_ + "' is already closed");
  if (size > 0 && std::fwrite(data, 1, size, file_) != size) fail("cannot write");
}

void AtomicFile::commit() {
  if (file_ == nullptr) throw OutputError("output file '" + path_ + "' is already closed");
  if (std::fflush(file_) != 0) fail("cannot write");
  const int rc = std::fclose(file_);
  file_ = nullptr;
  if (rc != 0) fail("cannot close");
  if (std::rename(tmp_.c_str(), path_.c_str()) != 0) fail("cannot rename into");
  committed_ = true;
}

CsvWriter::CsvWriter(const std::string& path, const std::vector<std::string>& columns)
    : file_(path), columns_(columns.size()) {
  buffer_.reserve(1 << 20);
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (i > 0) buffer_.push_back(',');
    buffer_ += columns[i];
  }
  buffer_.push_back('\n');
}

void CsvWriter::endRow() {
  if (inRow_ != columns_) {
    throw std::logic_error("CSV row with " + std::to_string(inRow_) + " values, expected " +
                           std::to_string(columns_));
  }
  buffer_.push_back('\n');
  inRow_ = 0;
  if (buffer_.size() > (1u << 20) - 4096) flush();
}

void CsvWriter::flush() {
  file_.write(buffer_);
  buffer_.clear();
}

void CsvWriter::commit() {
  flush();
  file_.commit();
}

}  // namespace coopdyn::cli
