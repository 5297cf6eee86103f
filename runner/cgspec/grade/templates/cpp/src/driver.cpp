// The cgspec protocol driver (spec/protocol.md). Do not edit: your code goes in ops.cpp.
//
// Reads one JSON message per line on stdin and answers on stdout, one line each, flushed.
// Arguments are decoded into the spec's types here (a missing or mistyped argument, or an
// unknown enum value, is answered invalid_argument before your function is called). Print
// debugging output to std::cerr: stdout is the protocol. An exception you do not catch ends
// the program; the runner reports it as a crash of that vector.
//
// While an op's function still throws Unsupported (the stub), the arguments the driver would
// reject are answered unsupported too, so an op you have not written scores nothing: the driver
// finds out by calling the function once with placeholder arguments.
#include <cstdint>
#include <iostream>
#include <limits>
#include <map>
#include <set>
#include <string>

#include "cgtypes.hpp"
#include "ops.hpp"

namespace {

struct BadArgument : std::runtime_error {
    using std::runtime_error::runtime_error;
};

double number(const json& v, const std::string& where) {
    if (v.is_number()) return v.get<double>();
    if (v.is_string()) {
        const auto& s = v.get_ref<const std::string&>();
        if (s == "NaN") return std::numeric_limits<double>::quiet_NaN();
        if (s == "Infinity") return std::numeric_limits<double>::infinity();
        if (s == "-Infinity") return -std::numeric_limits<double>::infinity();
    }
    throw BadArgument(where + ": expected a number");
}

int64_t integer(const json& v, const std::string& where) {
    if (v.is_number_integer()) {
        if (v.is_number_unsigned() && v.get<uint64_t>() > static_cast<uint64_t>(INT64_MAX))
            throw BadArgument(where + ": integer out of range");
        return v.get<int64_t>();
    }
    throw BadArgument(where + ": expected an integer");
}

const json& arg(const json& args, const char* name) {
    auto it = args.find(name);
    if (it == args.end()) throw BadArgument(std::string("missing argument ") + name);
    return *it;
}

[[maybe_unused]] double as_number(const json& a, const char* n) { return number(arg(a, n), n); }
[[maybe_unused]] int64_t as_int(const json& a, const char* n) { return integer(arg(a, n), n); }
[[maybe_unused]] bool as_bool(const json& a, const char* n) {
    const json& v = arg(a, n);
    if (!v.is_boolean()) throw BadArgument(std::string(n) + ": expected true or false");
    return v.get<bool>();
}
[[maybe_unused]] std::string as_string(const json& a, const char* n, const std::set<std::string>& allowed = {}) {
    const json& v = arg(a, n);
    if (!v.is_string()) throw BadArgument(std::string(n) + ": expected a string");
    std::string s = v.get<std::string>();
    if (!allowed.empty() && !allowed.count(s)) throw BadArgument(std::string(n) + ": unknown value " + s);
    return s;
}
template <size_t N>
std::array<double, N> as_numbers(const json& a, const char* n) {
    const json& v = arg(a, n);
    if (!v.is_array() || v.size() != N) throw BadArgument(std::string(n) + ": expected " + std::to_string(N) + " numbers");
    std::array<double, N> out{};
    for (size_t i = 0; i < N; ++i) out[i] = number(v[i], std::string(n) + "[" + std::to_string(i) + "]");
    return out;
}
[[maybe_unused]] Point as_point(const json& a, const char* n) { return as_numbers<2>(a, n); }
[[maybe_unused]] Vec3 as_vec3(const json& a, const char* n) { return as_numbers<3>(a, n); }
[[maybe_unused]] Window as_window(const json& a, const char* n) {
    const json& v = arg(a, n);
    if (!v.is_object()) throw BadArgument(std::string(n) + ": expected an object xmin, ymin, xmax, ymax");
    return Window{as_number(v, "xmin"), as_number(v, "ymin"), as_number(v, "xmax"), as_number(v, "ymax")};
}
[[maybe_unused]] Image as_image(const json& a, const char* n) {
    const json& v = arg(a, n);
    if (!v.is_object()) throw BadArgument(std::string(n) + ": expected an image object");
    Image im{as_int(v, "width"), as_int(v, "height"), as_int(v, "channels"), as_int(v, "maxval"), {}};
    const json& px = arg(v, "pixels");
    if (!px.is_array()) throw BadArgument(std::string(n) + ".pixels: expected an array of integers");
    im.pixels.reserve(px.size());
    for (const auto& p : px) im.pixels.push_back(integer(p, std::string(n) + ".pixels"));
    return im;
}
[[maybe_unused]] const json& as_json(const json& a, const char* n) { return arg(a, n); }
[[maybe_unused]] const json& as_object(const json& a, const char* n) {
    const json& v = arg(a, n);
    if (!v.is_object()) throw BadArgument(std::string(n) + ": expected an object");
    return v;
}

// generated from the op catalogue @@CATALOGUE_VERSION@@
const char* const OPS[] = {
@@OPS_LIST@@
};

json dispatch(const std::string& op, const json& a) {
@@DISPATCH@@
    throw Unsupported(op);
}

json probe(const std::string& op) {
@@PROBE@@
    throw Unsupported(op);
}

bool is_stub(const std::string& op) {
    static std::map<std::string, bool> known;
    auto it = known.find(op);
    if (it != known.end()) return it->second;
    bool stub = false;
    try {
        probe(op);
    } catch (const Unsupported&) {
        stub = true;
    } catch (...) {
    }
    known[op] = stub;
    return stub;
}

void send(const json& msg) {
    std::cout << msg.dump() << '\n';
    std::cout.flush();
}

}  // namespace

int main() {
    std::ios::sync_with_stdio(false);
    std::string line;
    while (std::getline(std::cin, line)) {
        json msg = json::parse(line);
        const std::string type = msg.value("type", "");
        if (type == "hello") {
            json ops = json::array();
            for (const char* op : OPS) ops.push_back(op);
            send({{"type", "hello"}, {"protocol", 1}, {"name", "student"}, {"language", "cpp"},
                  {"version", "0.1.0"}, {"ops", ops}});
        } else if (type == "call") {
            const json& id = msg["id"];
            try {
                const json& args = msg.at("args");
                if (!args.is_object()) throw BadArgument("args is not an object");
                json value = dispatch(msg.at("op").get<std::string>(), args);
                send({{"type", "result"}, {"id", id}, {"value", value}});
            } catch (const BadArgument& e) {
                if (is_stub(msg.at("op").get<std::string>()))
                    send({{"type", "unsupported"}, {"id", id}});
                else
                    send({{"type", "error"}, {"id", id}, {"code", "invalid_argument"}, {"message", e.what()}});
            } catch (const Unsupported&) {
                send({{"type", "unsupported"}, {"id", id}});
            } catch (const SpecError& e) {
                json reply = {{"type", "error"}, {"id", id}, {"code", e.code}, {"message", e.what()}};
                if (!e.detail.empty()) reply["detail"] = e.detail;
                send(reply);
            }
        } else if (type == "bye") {
            return 0;
        }
    }
    return 0;
}
