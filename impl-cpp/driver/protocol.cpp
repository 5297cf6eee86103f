#include "protocol.h"

#include <istream>
#include <ostream>
#include <string>

#include "cgref/errors.h"

#ifndef CGREF_VERSION
#define CGREF_VERSION "0.1.0"
#endif

namespace cgref::wire {

namespace {

// Replies keep their keys in the order spec/protocol.md shows them.
using ordered = nlohmann::ordered_json;

void reply(const ordered &msg, std::ostream &out) {
    // One line per reply, flushed: the runner pipelines calls (spec/protocol.md#pipelining).
    out << msg.dump() << '\n' << std::flush;
}

bool blank(const std::string &line) {
    return line.find_first_not_of(" \t\r\n\f\v") == std::string::npos;
}

}  // namespace

json answer(const json &msg, const OpTable &ops) {
    json id = msg.contains("id") ? msg["id"] : json(nullptr);
    auto op = msg.find("op");
    auto fn = op != msg.end() && op->is_string() ? ops.find(op->get<std::string>()) : ops.end();
    if (fn == ops.end()) return {{"type", "unsupported"}, {"id", id}};
    const json args = msg.contains("args") ? msg["args"] : json(nullptr);
    try {
        return {{"type", "result"}, {"id", id}, {"value", fn->second(args)}};
    } catch (const CgError &e) {
        json err = {{"type", "error"}, {"id", id}, {"code", e.code}, {"message", e.what()}};
        if (e.detail) err["detail"] = *e.detail;
        return err;
    }
    // Any other exception is a bug: it propagates and the driver crashes, honestly.
}

int serve(std::istream &in, std::ostream &out, const OpTable &ops) {
    std::string line;
    while (std::getline(in, line)) {
        if (blank(line)) continue;
        json msg = json::parse(line);
        const json type = msg.is_object() && msg.contains("type") ? msg["type"] : json(nullptr);
        if (type == "hello") {
            ordered names = ordered::array();
            for (const auto &entry : ops) names.push_back(entry.first);  // std::map: sorted
            reply({{"type", "hello"},
                   {"protocol", 1},
                   {"name", "cgref-cpp"},
                   {"language", "cpp"},
                   {"version", CGREF_VERSION},
                   {"ops", names}},
                  out);
        } else if (type == "call") {
            json a = answer(msg, ops);
            ordered r = {{"type", a["type"]}, {"id", a["id"]}};
            for (const char *key : {"value", "code", "message", "detail"})
                if (a.contains(key)) r[key] = ordered(a[key]);
            reply(r, out);
        } else if (type == "bye") {
            break;
        }
        // Other message types are not for an implementation; they get no reply.
    }
    return 0;
}

}  // namespace cgref::wire
