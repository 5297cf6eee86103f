// Protocol v1 (spec/protocol.md): JSON Lines in, one reply line per message, in order.
#pragma once

#include <iosfwd>

#include "wire.h"

namespace cgref::wire {

// The reply to one `call` message: result, error or unsupported.
json answer(const json &msg, const OpTable &ops);

// Read `in` line by line, answering each message and flushing after each reply, until
// `bye` or end of input; returns the exit status (0). Lines that are not JSON are a
// bug of the peer and throw (the runner reports the crash).
int serve(std::istream &in, std::ostream &out, const OpTable &ops);

}  // namespace cgref::wire
