// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
/**
 * Internal to CenterlineVote::Filters (not installed, not wrapped).
 *
 * Lines of a text buffer and the numbers on them, for the text readers
 * (vtkOFFReader, vtkPointListReader): line numbers kept for the errors.
 */
#ifndef CenterlineVoteTextLines_h
#define CenterlineVoteTextLines_h

#include <cctype>
#include <charconv>
#include <fstream>
#include <string>
#include <string_view>
#include <system_error>

namespace centerlinevote
{
// Lines of a buffer, comments and surrounding blanks removed, blank lines skipped.
class Lines
{
public:
  Lines(const char* begin, const char* end)
    : Cursor(begin)
    , End(end)
  {
  }

  bool Next(std::string_view& line)
  {
    while (this->Cursor < this->End)
    {
      const char* start = this->Cursor;
      const long number = this->LineNumber;
      const char* stop = start;
      while (stop < this->End && *stop != '\n' && *stop != '\r')
      {
        ++stop;
      }
      this->Cursor = stop;
      while (this->Cursor < this->End && (*this->Cursor == '\n' || *this->Cursor == '\r'))
      {
        this->LineNumber += (*this->Cursor == '\n');
        ++this->Cursor;
      }
      const char* hash = start;
      while (hash < stop && *hash != '#')
      {
        ++hash;
      }
      std::string_view text(start, hash - start);
      const size_t first = text.find_first_not_of(" \t\f\v");
      if (first == std::string_view::npos)
      {
        continue; // blank or comment only
      }
      text = text.substr(first, text.find_last_not_of(" \t\f\v") + 1 - first);
      this->Current = number;
      line = text;
      return true;
    }
    return false;
  }

  /** 1-based number of the line returned last. */
  long GetLineNumber() const { return this->Current; }

private:
  const char* Cursor;
  const char* End;
  long LineNumber = 1;
  long Current = 0;
};

// Numbers (or words) of a line, one at a time, separated by blanks or by
// `delimiter` (with blanks around it), when one is given.
class Tokens
{
public:
  explicit Tokens(std::string_view text, char delimiter = 0)
    : Text(text)
    , Delimiter(delimiter)
  {
  }

  template <typename T>
  bool Read(T& value)
  {
    this->SkipBlanks();
    if (this->Position >= this->Text.size())
    {
      return false;
    }
    const char* begin = this->Text.data() + this->Position;
    const char* end = this->Text.data() + this->Text.size();
    if (*begin == '+')
    {
      ++begin;
    }
    const auto result = std::from_chars(begin, end, value);
    if (result.ec != std::errc() || (result.ptr < end && !this->IsSeparator(*result.ptr)))
    {
      return false;
    }
    this->Position = result.ptr - this->Text.data();
    return true;
  }

  std::string_view Word()
  {
    this->SkipBlanks();
    const size_t start = this->Position;
    while (this->Position < this->Text.size() && !this->IsSeparator(this->Text[this->Position]))
    {
      ++this->Position;
    }
    return this->Text.substr(start, this->Position - start);
  }

  bool AtEnd()
  {
    this->SkipBlanks();
    return this->Position >= this->Text.size();
  }

private:
  bool IsSeparator(char c) const
  {
    return std::isspace(static_cast<unsigned char>(c)) || (this->Delimiter && c == this->Delimiter);
  }

  // Blanks, and at most one delimiter among them.
  void SkipBlanks()
  {
    bool delimiter = false;
    while (this->Position < this->Text.size() && this->IsSeparator(this->Text[this->Position]))
    {
      if (this->Text[this->Position] == this->Delimiter && this->Delimiter)
      {
        if (delimiter)
        {
          return; // an empty field: the next Read fails on it
        }
        delimiter = true;
      }
      ++this->Position;
    }
  }
  std::string_view Text;
  char Delimiter = 0;
  size_t Position = 0;
};

/**
 * The whole of file `name` in `buffer` (a text reader parses it at once); false,
 * with `error` a sentence, when it cannot be opened or read.
 */
inline bool ReadWholeFile(const std::string& name, std::string& buffer, std::string& error)
{
  std::ifstream file(name, std::ios::binary | std::ios::ate);
  if (!file)
  {
    error = "Cannot open '" + name + "'.";
    return false;
  }
  const std::streamoff size = file.tellg();
  buffer.assign(static_cast<size_t>(size > 0 ? size : 0), '\0');
  file.seekg(0);
  file.read(&buffer[0], size);
  if (!file)
  {
    error = "Cannot read '" + name + "'.";
    return false;
  }
  return true;
}

/**
 * The text a reader parses: its input string (`name` "input string") when it
 * reads from one, else the whole of its file, read into `storage` (`name` the
 * file's, quoted). Null, with `error` a sentence (`what` names the kind of file),
 * when there is no file name or the file cannot be read.
 */
inline const std::string* ReaderText(bool fromString, const std::string& inputString,
  const std::string& fileName, const char* what, std::string& storage, std::string& name,
  std::string& error)
{
  if (fromString)
  {
    name = "input string";
    return &inputString;
  }
  if (fileName.empty())
  {
    error = std::string("No FileName: set the ") + what + " to read.";
    return nullptr;
  }
  if (!ReadWholeFile(fileName, storage, error))
  {
    return nullptr;
  }
  name = "'" + fileName + "'";
  return &storage;
}

/** Up to `bytes` from the start of file `name` (for CanReadFile); empty if it cannot be read. */
inline std::string ReadHead(const char* name, size_t bytes)
{
  std::ifstream file(name ? name : "", std::ios::binary);
  std::string head(file ? bytes : 0, '\0');
  if (file)
  {
    file.read(&head[0], static_cast<std::streamsize>(head.size()));
    head.resize(static_cast<size_t>(file.gcount()));
  }
  return head;
}

} // namespace centerlinevote

#endif
