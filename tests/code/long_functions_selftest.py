#!/usr/bin/env python3
"""The long-function scan finds what it should: a free function, a member defined in its class,
a constructor with an initialiser list, each of a known length, and nothing in a class, an
enum, a brace initialiser or a comment."""
import importlib.util
import pathlib
import sys

spec = importlib.util.spec_from_file_location("long_functions", sys.argv[1])
scan = importlib.util.module_from_spec(spec)
spec.loader.exec_module(scan)

body = "\n".join(f"  x += {k};" for k in range(10))
source = f"""#include <vector>
// void commented_out() {{ }}
namespace outer {{
enum class Colour {{ red, green }};
const std::vector<int> table = {{1, 2, 3}};
int free_function(int x) {{
{body}
  return x;
}}
struct Holder {{
  Holder(int a) : a_(a), b_{{a}} {{
{body}
  }}
  template <class T> void member(T x) const {{
    auto f = [&] {{ return "}} braces in a string {{"; }};
{body}
  }}
  int a_, b_;
}};
}}  // namespace outer
"""
found = {name: last - first + 1 for name, first, last in scan.functions(scan.strip_code(source))}
expected = {"free_function": 13, "Holder": 12, "member": 13}
if found != expected:
    print(f"found {found}, expected {expected}")
    sys.exit(1)
print("long-function scan: ok")
