// cgref-driver: the C++ reference implementation behind protocol v1 (spec/protocol.md).
#include <iostream>

#include "protocol.h"

int main() {
    std::ios::sync_with_stdio(false);
    return cgref::wire::serve(std::cin, std::cout, cgref::wire::op_table());
}
