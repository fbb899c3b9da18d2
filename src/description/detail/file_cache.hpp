#pragma once
// Values made from files, made once for each content of a file: the experiment loader loads its
// world once per grid value and the runner once per trial, and decoding the same PNGs and meshes
// again was most of a world's load time. The key holds the file's bytes, so a file edited between
// loads is read again. Thread-safe (the runner loads worlds on several threads).
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <optional>
#include <sstream>
#include <string>
#include <tuple>
#include <utility>

namespace zt::desc::detail {

inline std::optional<std::string> fileBytes(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return std::nullopt;
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream bytes;
  bytes << in.rdbuf();
  if (in.bad()) return std::nullopt;
  return std::move(bytes).str();
}

// Extra: what else the value depends on (a mesh's scale). capacity: entries kept before the cache
// is emptied, which bounds a fuzzer's stream of new files.
template <class Value, class Extra>
class FileCache {
 public:
  explicit FileCache(std::size_t capacity) : capacity_(capacity) {}

  // make(path) builds the value, throwing on a bad file (nothing is kept then).
  template <class Make>
  Value get(const std::filesystem::path& path, const Extra& extra, Make make) {
    std::optional<std::string> bytes = fileBytes(path);
    if (!bytes) return make(path);  // make names the problem
    Key key{path.string(), extra, std::move(*bytes)};
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (auto it = values_.find(key); it != values_.end()) return it->second;
    }
    Value value = make(path);
    std::lock_guard<std::mutex> lock(mutex_);
    if (values_.size() >= capacity_) values_.clear();
    values_.emplace(std::move(key), value);
    return value;
  }

 private:
  using Key = std::tuple<std::string, Extra, std::string>;
  std::size_t capacity_;
  std::mutex mutex_;
  std::map<Key, Value> values_;
};

}  // namespace zt::desc::detail
