// Fuzz target: arbitrary bytes into the readers behind every command's input
// files and into the link tools' JSON, chosen by the first byte - JSON (parse_json_text with its depth
// limit, then every reckon JSON helper on what it returns), a TOML table read
// as an experiment reader reads it, a CSV table - and the error each one
// throws rendered as the one error line. The properties: a reader either
// returns or throws InputError (anything else traps), the error line is one
// printable line within its limit, and ASan/UBSan see no memory error.
#include <cstdint>
#include <cstring>
#include <span>
#include <exception>
#include <string>

#include <toml++/toml.h>

#include "common/error.h"
#include "common/error_line.h"
#include "common/json_file.h"
#include "common/toml_table.h"
#include "link/frame.h"
#include "stats/csv.h"
#include "studies/link_json.h"

using namespace reckon;

namespace {

void require(bool ok) {
  if (!ok) __builtin_trap();
}

// The line the programs print for e: one line, printable ASCII, bounded.
void check_error_line(const InputError& e) {
  const std::string line = printable_text(std::string(e.field()) + " = " + e.value() + ": " + e.why(), kMaxErrorLineChars);
  require(line.size() <= kMaxErrorLineChars);
  for (const char c : line) require(c >= 0x20 && c < 0x7f);
}

void read_json(const std::string& text) {
  const nlohmann::json j = parse_json_text("--model", "fuzz.json", text);
  (void)first_non_finite(j);
  require(short_json(j).size() <= 40);
}

void read_toml(const std::string& text) {
  toml::table root;
  try {
    root = toml::parse(std::string_view(text), std::string_view("fuzz.toml"));
  } catch (const toml::parse_error&) {
    return;  // the readers turn this into an InputError naming the line
  }
  // Every key read as each type a reader asks for: each either returns a
  // value or throws InputError naming the key.
  TomlTable t(&root, "fuzz");
  for (const auto& [key, node] : root) {
    const std::string k(key.str());
    (void)node;
    for (int kind = 0; kind < 6; ++kind) {
      try {
        switch (kind) {
          case 0: (void)t.number(k, 0.0); break;
          case 1: (void)t.integer(k, 0); break;
          case 2: (void)t.integer64(k, 0); break;
          case 3: (void)t.boolean(k, false); break;
          case 4: (void)t.string(k, ""); break;
          case 5: (void)t.numbers(k); break;
        }
      } catch (const InputError& e) {
        check_error_line(e);
      }
    }
    try {
      (void)t.sub(k);
      (void)t.tables(k);
    } catch (const InputError& e) {
      check_error_line(e);
    }
  }
}

void read_csv(const std::string& text) {
  const stats::Table table = stats::parse_csv(text, "fuzz.csv");
  for (const auto& row : table.rows) require(row.size() == table.columns.size());
}

// Hostile datagrams, decoded and printed as listen prints them: the document
// dumps (valid UTF-8, no exception) and holds no NaN or infinity.
void render_frames(const std::string& bytes) {
  link::FrameParser parser;
  parser.feed_datagram(std::span(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()));
  link::Message m(*link::find_message(0u));
  nlohmann::json all = nlohmann::json::array();
  while (parser.next(m)) all.push_back(studies::message_fields_json(m));
  require(first_non_finite(all).empty());
  (void)all.dump();
  (void)studies::drops_json(parser.dropped()).dump();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  try {
    switch (data[0] % 4) {
      case 0: read_json(text); break;
      case 1: read_toml(text); break;
      case 2: read_csv(text); break;
      case 3: render_frames(text); break;
    }
  } catch (const InputError& e) {
    check_error_line(e);
  } catch (...) {
    require(false);  // a reader let another exception out: a raw library message would reach the user
  }
  return 0;
}
