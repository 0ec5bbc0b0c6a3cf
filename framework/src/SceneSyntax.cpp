// Reading the YAML text itself, and saying what a syntax error usually means. The parser's
// own message names the token where it gave up, often far from the mistake: a tab in the
// indentation, a bracket never closed, a line indented differently from its siblings. Those
// are looked for in the text and reported where they are.

#include "SceneSyntax.h"

#include <yaml-cpp/eventhandler.h>

#include <optional>
#include <sstream>
#include <utility>

namespace weft::detail {

namespace {

// Where each document of a YAML text starts; nothing else of the events is kept.
class DocumentStarts : public YAML::EventHandler {
public:
    std::vector<YAML::Mark> marks;

    void OnDocumentStart(const YAML::Mark& mark) override { marks.push_back(mark); }
    void OnDocumentEnd() override {}
    void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
    void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
    void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  const std::string&) override {}
    void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                         YAML::EmitterStyle::value) override {}
    void OnSequenceEnd() override {}
    void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                    YAML::EmitterStyle::value) override {}
    void OnMapEnd() override {}
};

}  // namespace

// YAML::LoadAll, except that it returns. yaml-cpp 0.7 leaves a ',' outside any [ ] or { }
// (a text that is just `,`, or `[a]` then `,`) in place and starts an empty document at it
// again and again until memory runs out. A document that starts where the one before it
// started is that token: reported as a syntax error, before LoadAll sees the text.
std::vector<YAML::Node> loadDocuments(const std::string& text) {
    std::istringstream in(text);
    YAML::Parser parser(in);
    DocumentStarts starts;
    while (parser.HandleNextDocument(starts)) {
        const auto& m = starts.marks;
        if (m.size() >= 2 && m[m.size() - 1].pos == m[m.size() - 2].pos)
            throw YAML::ParserException(m.back(), "a ',' outside a [list] or a {map}");
    }
    return YAML::LoadAll(text);
}

namespace {

// The first tab in the leading whitespace of a line: YAML indents with spaces only.
std::optional<Where> tabInIndentation(const std::string& text) {
    int line = 1, column = 1;
    bool leading = true;
    for (char c : text) {
        if (c == '\n') {
            ++line;
            column = 1;
            leading = true;
            continue;
        }
        if (leading && c == '\t') return Where{line, column};
        if (c != ' ') leading = false;
        ++column;
    }
    return std::nullopt;
}

// Brackets outside quotes and comments: the first '}' or ']' that closes the wrong kind or
// none, and the innermost '{' or '[' left open at the end.
struct Brackets {
    std::optional<std::pair<Where, char>> stray;
    std::optional<std::pair<Where, char>> unclosed;
};

Brackets scanBrackets(const std::string& text) {
    Brackets result;
    std::vector<std::pair<Where, char>> open;
    int line = 1, column = 0;
    char quote = 0;  // the quote character of the scalar being read, or 0
    bool comment = false;
    char previous = '\n';
    for (std::size_t k = 0; k < text.size(); ++k) {
        const char c = text[k];
        ++column;
        if (c == '\n') {
            ++line;
            column = 0;
            comment = false;
            if (quote == '\'') quote = 0;  // a plain line break ends nothing else here
            previous = c;
            continue;
        }
        if (comment) continue;
        if (quote) {
            if (quote == '"' && c == '\\') {
                ++k;
                ++column;
            } else if (c == quote) {
                quote = 0;
            }
            previous = c;
            continue;
        }
        const bool separated = std::string(" \t\n[{,:").find(previous) != std::string::npos;
        if (c == '#' && (previous == ' ' || previous == '\t' || previous == '\n')) {
            comment = true;
        } else if ((c == '"' || c == '\'') && separated) {
            quote = c;
        } else if (c == '{' || c == '[') {
            open.push_back({Where{line, column}, c});
        } else if (c == '}' || c == ']') {
            if (!open.empty() && open.back().second == (c == '}' ? '{' : '['))
                open.pop_back();
            else if (!result.stray)
                result.stray = {Where{line, column}, c};
        }
        previous = c;
    }
    if (!open.empty()) result.unclosed = open.back();
    return result;
}

std::string whereText(Where w) {
    return "line " + std::to_string(w.line) + ", column " + std::to_string(w.column);
}

}  // namespace

void reportSyntaxError(SceneReader& reader, const std::string& text,
                       const YAML::ParserException& e) {
    const Where at = whereOf(e.mark);
    const std::string where = at.line > 0 ? " at " + whereText(at) : std::string();
    if (const auto tab = tabInIndentation(text)) {
        reader.error(*tab,
                     "YAML syntax error: a tab in the indentation; YAML indents with spaces only"
                     " (the parser says: " +
                         e.msg + where + ")");
        return;
    }
    const bool flow = e.msg == YAML::ErrorMsg::END_OF_MAP_FLOW ||
                      e.msg == YAML::ErrorMsg::END_OF_SEQ_FLOW || e.msg == YAML::ErrorMsg::FLOW_END;
    const Brackets brackets = flow ? scanBrackets(text) : Brackets{};
    if (brackets.stray) {
        const char stray = brackets.stray->second;
        std::string message = std::string("YAML syntax error: this '") + stray + "' closes no '" +
                              (stray == '}' ? '{' : '[') + "'";
        if (brackets.unclosed)
            message += std::string("; the '") + brackets.unclosed->second + "' at " +
                       whereText(brackets.unclosed->first) + " is still open";
        reader.error(brackets.stray->first, message + " (the parser says: " + e.msg + ")");
        return;
    }
    if (brackets.unclosed) {
        const char opener = brackets.unclosed->second;
        reader.error(brackets.unclosed->first, std::string("YAML syntax error: this '") + opener +
                                                   "' is never closed by a '" +
                                                   (opener == '{' ? '}' : ']') +
                                                   "' (the parser says: " + e.msg + where + ")");
        return;
    }
    std::string hint;
    if (e.msg == YAML::ErrorMsg::END_OF_MAP || e.msg == YAML::ErrorMsg::END_OF_SEQ)
        hint = "; check the indentation of this line: the keys of one map, and the items of one "
               "list, start in the same column";
    else if (e.msg == YAML::ErrorMsg::MAP_VALUE)
        hint = "; check the indentation, or quote a value that holds ': '";
    reader.error(at, "YAML syntax error: " + e.msg + hint);
}

}  // namespace weft::detail
