#include "mm/scenario/output/csv.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <utility>

namespace mm::scenario {
namespace {

// 64 KiB: a 125 Hz row of ~40 columns is ~500 bytes, so a flush every ~1 s of simulated time.
constexpr std::size_t kBufferBytes = 1 << 16;

std::string ErrnoText() { return std::strerror(errno); }

[[noreturn]] void ThrowIo(const std::string& what, const std::string& path) {
  throw std::runtime_error(what + " '" + path + "': " + ErrnoText());
}

void CheckColumnName(const std::string& name) {
  if (name.empty() || name.find_first_of(",\"\r\n") != std::string::npos) {
    throw std::invalid_argument("CSV column name '" + name +
                                "': expected a non-empty name without ',', '\"' or line breaks");
  }
}

}  // namespace

std::string CsvQuoted(std::string s) {
  for (std::size_t i = s.find('"'); i != std::string::npos; i = s.find('"', i + 2)) {
    s.insert(i, 1, '"');
  }
  return "\"" + s + "\"";
}

std::size_t FormatCsvNumber(double value, char* out) {
  if (std::isnan(value)) return std::memcpy(out, "nan", 3), 3;
  if (std::isinf(value)) {
    if (value > 0) return std::memcpy(out, "inf", 3), 3;
    return std::memcpy(out, "-inf", 4), 4;
  }
  // to_chars(general, 9) is "%.9g" without the locale or a format-string parse.
  const auto res = std::to_chars(out, out + kMaxNumberChars, value, std::chars_format::general, 9);
  return static_cast<std::size_t>(res.ptr - out);
}

CsvWriter::CsvWriter(std::string path, std::vector<std::string> columns)
    : path_(std::move(path)), temp_path_(path_ + ".tmp"), columns_(std::move(columns)) {
  if (columns_.empty()) throw std::invalid_argument("CsvWriter '" + path_ + "': no columns");
  for (const std::string& c : columns_) CheckColumnName(c);
  // Room for the longest row, so AppendRow only needs to flush before writing a row.
  buffer_.resize(std::max(kBufferBytes, columns_.size() * (kMaxNumberChars + 1) + 1));
  file_ = std::fopen(temp_path_.c_str(), "wb");
  if (!file_) ThrowIo("cannot create", temp_path_);
  std::string header;
  for (std::size_t i = 0; i < columns_.size(); ++i) {
    if (i) header += ',';
    header += columns_[i];
  }
  header += '\n';
  if (std::fwrite(header.data(), 1, header.size(), file_) != header.size()) {
    const std::string err = ErrnoText();
    std::fclose(file_);  // the destructor does not run for a throwing constructor
    std::remove(temp_path_.c_str());
    throw std::runtime_error("cannot write '" + temp_path_ + "': " + err);
  }
}

CsvWriter::~CsvWriter() {
  if (committed_) return;
  if (file_) std::fclose(file_);
  std::remove(temp_path_.c_str());
}

void CsvWriter::AppendRow(const double* values, std::size_t count) {
  if (count != columns_.size()) {
    throw std::invalid_argument("CsvWriter '" + path_ + "': row of " + std::to_string(count) +
                                " values, expected " + std::to_string(columns_.size()));
  }
  if (committed_) throw std::runtime_error("CsvWriter '" + path_ + "': row after Commit()");
  if (buffer_.size() - used_ < count * (kMaxNumberChars + 1) + 1) Flush();
  char* p = buffer_.data() + used_;
  for (std::size_t i = 0; i < count; ++i) {
    if (i) *p++ = ',';
    p += FormatCsvNumber(values[i], p);
  }
  *p++ = '\n';
  used_ = static_cast<std::size_t>(p - buffer_.data());
  ++num_rows_;
}

void CsvWriter::Flush() {
  if (used_ == 0) return;
  if (std::fwrite(buffer_.data(), 1, used_, file_) != used_) ThrowIo("cannot write", temp_path_);
  used_ = 0;
}

void CsvWriter::Commit() {
  if (committed_) return;
  Flush();
  const bool closed = std::fclose(file_) == 0;
  file_ = nullptr;
  if (!closed) ThrowIo("cannot write", temp_path_);
  if (std::rename(temp_path_.c_str(), path_.c_str()) != 0) {
    ThrowIo("cannot rename '" + temp_path_ + "' to", path_);
  }
  committed_ = true;
}

void WriteFileAtomically(const std::string& path, const std::string& text) {
  const std::string temp = path + ".tmp";
  std::FILE* f = std::fopen(temp.c_str(), "wb");
  if (!f) ThrowIo("cannot create", temp);
  const bool written = std::fwrite(text.data(), 1, text.size(), f) == text.size();
  const bool closed = std::fclose(f) == 0;
  if (!written || !closed) {
    const std::string err = ErrnoText();
    std::remove(temp.c_str());
    throw std::runtime_error("cannot write '" + temp + "': " + err);
  }
  if (std::rename(temp.c_str(), path.c_str()) != 0) {
    const std::string err = ErrnoText();
    std::remove(temp.c_str());
    throw std::runtime_error("cannot rename '" + temp + "' to '" + path + "': " + err);
  }
}

void WriteMetricsCsv(const std::string& path, const Metrics& metrics) {
  // Reserved up front so that the number of allocations does not depend on the values' lengths
  // (the allocation tests compare runs of different durations).
  std::size_t names = 0;
  for (const auto& m : metrics) names += m.first.size() + 1;
  std::string header, values;
  header.reserve(names + 1);
  values.reserve(metrics.size() * (kMaxNumberChars + 1) + 1);
  char buf[kMaxNumberChars];
  for (std::size_t i = 0; i < metrics.size(); ++i) {
    CheckColumnName(metrics[i].first);
    if (i) {
      header += ',';
      values += ',';
    }
    header += metrics[i].first;
    values.append(buf, FormatCsvNumber(metrics[i].second, buf));
  }
  header += '\n';
  values += '\n';
  std::string text;
  text.reserve(header.capacity() + values.capacity());
  text += header;
  text += values;
  WriteFileAtomically(path, text);
}

}  // namespace mm::scenario
