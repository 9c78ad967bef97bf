// KeyValues: Source's text key/value format (VMT, VMF, .res, gameinfo.txt).
//
// A KeyValues node has a name and either a string value or an ordered list of subkeys.
// Duplicate names are kept in order; lookups are ASCII case-insensitive and return the first
// match. LoadFromBuffer/LoadFromFile fill `this` with the file's root keys as subkeys (Source
// makes `this` the first root key instead; see docs/keyvalues.md for that and other differences).
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "tier1/diagnostic.h"

namespace p9 {

// Reads a whole file; nullopt when it cannot be opened. Lets callers load from search paths.
using KeyValuesFileReader = std::function<std::optional<std::string>(const std::filesystem::path&)>;

// Source's token buffer is 4096 bytes including the terminator, so a token holds 4095 bytes.
inline constexpr std::size_t kKeyValuesTokenLimit = 4095;

struct KeyValuesOptions {
  // `\n \t \\ \"` inside quoted tokens (Source: UsesEscapeSequences). Other backslashes stay
  // literal so Windows paths such as "dev\dev_blend" survive.
  bool escapes = true;
  // Symbols that are true in [$NAME] conditionals. Default: a Linux PC as Source 2013 sees it,
  // where $WIN32 means "is a PC" ({"WIN32", "LINUX", "POSIX"}).
  std::vector<std::string> conditional_symbols = {"WIN32", "LINUX", "POSIX"};
  // Blocks nested deeper than this are skipped with an error (keeps every later pass bounded).
  int max_depth = 256;
  // #include/#base chains deeper than this are an error (also catches cycles).
  int max_include_depth = 16;
  // Null: read from the local file system.
  KeyValuesFileReader read_file;
};

struct KeyValuesWriteOptions {
  bool escapes = true;  // write \" \\ \n \t; off writes raw bytes as Source does by default
  char indent = '\t';
};

class KeyValues {
 public:
  explicit KeyValues(std::string_view name = {});
  ~KeyValues();
  KeyValues(const KeyValues&) = delete;
  KeyValues& operator=(const KeyValues&) = delete;

  // ---- loading: replace this node's subkeys with the root keys of the text --------------
  // Returns true when no error was reported. Diagnostics may be null.
  [[nodiscard]] bool LoadFromBuffer(std::string_view resource_name, std::string_view text,
                                    Diagnostics* diagnostics = nullptr, const KeyValuesOptions& options = {});
  [[nodiscard]] bool LoadFromFile(const std::filesystem::path& path, Diagnostics* diagnostics = nullptr,
                                  const KeyValuesOptions& options = {});

  // ---- writing: this node's subkeys as root keys, so Save∘Load round-trips -----------------
  std::string SaveToString(const KeyValuesWriteOptions& options = {}) const;
  [[nodiscard]] bool SaveToFile(const std::filesystem::path& path, const KeyValuesWriteOptions& options = {}) const;
  // This node itself (name and block or value), as Source's RecursiveSaveToFile writes it.
  std::string WriteNode(const KeyValuesWriteOptions& options = {}) const;

  // ---- name and value ---------------------------------------------------------------------
  const std::string& GetName() const { return name_; }
  // A node is a block when it was written with braces or has subkeys; else it holds a value.
  bool IsBlock() const { return is_block_ || !children_.empty(); }
  const std::string& GetValue() const { return value_; }
  void SetValue(std::string_view value);
  void MarkBlock() { is_block_ = true; }

  // ---- lookup: "a/b/c" descends, as Source's FindKey does -----------------------------------
  KeyValues* FindKey(std::string_view path);
  const KeyValues* FindKey(std::string_view path) const;
  KeyValues* FindKey(std::string_view path, bool create);

  // Source semantics: a missing key or a block gives the default; a value that is not a number
  // gives what atoi/atof give (the leading number, else 0).
  const char* GetString(std::string_view path = {}, const char* default_value = "") const;
  int GetInt(std::string_view path = {}, int default_value = 0) const;
  float GetFloat(std::string_view path = {}, float default_value = 0.0f) const;
  bool GetBool(std::string_view path = {}, bool default_value = false) const;
  bool IsEmpty(std::string_view path = {}) const;

  // Set the first key at path (created when missing) to a value.
  void SetString(std::string_view path, std::string_view value);
  void SetInt(std::string_view path, int value);
  void SetFloat(std::string_view path, float value);

  // ---- subkeys, in file order ----------------------------------------------------------------
  std::size_t GetSubKeyCount() const { return children_.size(); }
  KeyValues* GetSubKey(std::size_t index) const { return children_[index].get(); }
  KeyValues* GetFirstSubKey() const;
  KeyValues* GetNextKey() const;  // the next sibling, null at the end or at a root
  KeyValues* GetFirstTrueSubKey() const;  // blocks only
  KeyValues* GetNextTrueSubKey() const;
  KeyValues* GetFirstValue() const;  // values only
  KeyValues* GetNextValue() const;

  KeyValues* AddSubKey(std::unique_ptr<KeyValues> key);
  KeyValues* CreateNewKey(std::string_view name);  // appends an empty block named `name`
  std::unique_ptr<KeyValues> RemoveSubKey(KeyValues* key);
  void Clear();  // removes every subkey and the value

  std::unique_ptr<KeyValues> MakeCopy() const;
  // Deep, order-sensitive comparison; names compare case-sensitively (what a round trip keeps).
  bool Equals(const KeyValues& other) const;

  // #base: adds every key of `base` missing here (matched case-insensitively, recursively);
  // keys this node already has win.
  void RecursiveMergeKeyValues(const KeyValues& base);

  // Range-for over subkeys: for (KeyValues& k : kv.SubKeys()).
  class SubKeyRange;
  SubKeyRange SubKeys() const;

 private:
  void Reindex(std::size_t from);

  std::string name_;
  std::string value_;
  bool is_block_ = false;
  KeyValues* parent_ = nullptr;
  std::size_t index_ = 0;  // position in parent_->children_, for O(1) GetNextKey
  std::vector<std::unique_ptr<KeyValues>> children_;
};

class KeyValues::SubKeyRange {
 public:
  class Iterator {
   public:
    using Inner = std::vector<std::unique_ptr<KeyValues>>::const_iterator;
    explicit Iterator(Inner it) : it_(it) {}
    KeyValues& operator*() const { return **it_; }
    Iterator& operator++() { ++it_; return *this; }
    bool operator!=(const Iterator& other) const { return it_ != other.it_; }
   private:
    Inner it_;
  };
  explicit SubKeyRange(const std::vector<std::unique_ptr<KeyValues>>& v) : v_(&v) {}
  Iterator begin() const { return Iterator(v_->begin()); }
  Iterator end() const { return Iterator(v_->end()); }
 private:
  const std::vector<std::unique_ptr<KeyValues>>* v_;
};

inline KeyValues::SubKeyRange KeyValues::SubKeys() const { return SubKeyRange(children_); }

// ASCII case-insensitive equality, the comparison Source's symbol table uses for key names.
bool KeyNameEquals(std::string_view a, std::string_view b);

// Evaluates a conditional such as "[$WIN32]", "[!$X360]" or "[$WIN32 && !$OSX]" against the
// true symbols. Returns nullopt when the expression is malformed.
[[nodiscard]] std::optional<bool> EvaluateConditional(std::string_view text, const std::vector<std::string>& symbols);

}  // namespace p9
