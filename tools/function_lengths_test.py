#!/usr/bin/env python3
"""tools/function_lengths.py: what counts as a function and its lines, and the ratchet."""
import os
import sys
import tempfile
import textwrap
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import function_lengths as fl  # noqa: E402


def spans(code):
    return {name: (first, last) for name, first, last in fl.functions(textwrap.dedent(code))}


class FunctionsTest(unittest.TestCase):
    def test_free_function_from_signature_to_closing_brace(self):
        self.assertEqual(spans("""\
            #include <x>
            int Add(int a,
                    int b) {
              return a + b;
            }
            """), {"Add": (2, 5)})

    def test_lambdas_count_in_the_function_that_holds_them(self):
        found = spans("""\
            void Outer() {
              auto f = [](int x) {
                return x;
              };
              f(1);
            }
            """)
        self.assertEqual(found, {"Outer": (1, 6)})

    def test_namespaces_classes_and_inline_members(self):
        found = spans("""\
            namespace mm::sim {
            namespace {
            struct Helper {
              int Get() const { return 1; }
             private:
              int n_ = 0;
            };
            }  // namespace
            class World {
             public:
              void Step();
              template <typename T>
              T Cast() const noexcept {
                return T();
              }
            };
            void World::Step() {
              if (true) {
              }
            }
            }  // namespace mm::sim
            """)
        self.assertEqual(found, {"Helper::Get": (4, 4), "World::Cast": (13, 15),
                                 "World::Step": (17, 20)})

    def test_braces_in_strings_comments_and_raw_strings_are_not_code(self):
        found = spans('''\
            const char* Text() {
              // a comment with a brace {
              /* and { another
                 } */
              const char* a = "{ \\" {";
              const char c = '{';
              return R"xml(<a>}}</a>)xml";
            }
            int After() { return 1'000; }
            ''')
        self.assertEqual(found, {"Text": (1, 8), "After": (9, 9)})

    def test_braces_in_macros_are_not_code(self):
        found = spans("""\
            #define OPEN_SCOPE namespace x {
            #define BLOCK(x) \\
              do { x; } while (0) {
            int F() {
            #ifdef A
              return 1;
            #endif
              return 2;
            }
            """)
        self.assertEqual(found, {"F": (4, 9)})

    def test_constructor_with_brace_initialised_members(self):
        found = spans("""\
            Foo::Foo(int n)
                : a_{n},
                  b_(n) {
              Init();
            }
            """)
        self.assertEqual(found, {"Foo::Foo": (1, 5)})

    def test_initialisers_and_control_blocks_are_not_functions(self):
        found = spans("""\
            const int kTable[] = {1, 2, 3};
            const auto kMake = [](int x) { return x; };
            struct Pod { int a; } pod = {1};
            enum class E { kA, kB };
            extern "C" {
            int Api(void) { return 0; }
            }
            """)
        self.assertEqual(found, {"Api": (6, 6)})

    def test_operators_and_template_functions(self):
        found = spans("""\
            template <typename T, typename U = std::vector<T>>
            bool operator==(const T& a, const U& b) {
              return true;
            }
            struct F {
              void operator()(int) const {}
            };
            """)
        self.assertEqual(found, {"operator==": (2, 4), "F::operator()": (6, 6)})


class RatchetTest(unittest.TestCase):
    def tree(self, lengths):
        root = tempfile.mkdtemp()
        os.makedirs(os.path.join(root, "src"))
        with open(os.path.join(root, "src", "a.cc"), "w") as f:
            for name, n in lengths.items():
                f.write(f"void {name}() {{\n" + "  x();\n" * (n - 2) + "}\n")
        return root

    def allowlist(self, root, text):
        path = os.path.join(root, "allow.txt")
        with open(path, "w") as f:
            f.write(text)
        return path

    def problems(self, lengths, allow):
        root = self.tree(lengths)
        return fl.check(fl.scan(root), self.allowlist(root, allow), limit=10)

    def test_listed_at_its_length_passes(self):
        self.assertEqual(self.problems({"Long": 12, "Short": 5}, "src/a.cc Long 12\n"), [])

    def test_an_unlisted_long_function_fails(self):
        (p,) = self.problems({"Long": 12, "New": 11}, "src/a.cc Long 12\n")
        self.assertIn("New is 11 lines (limit 10)", p)

    def test_a_listed_function_that_grew_fails(self):
        (p,) = self.problems({"Long": 13}, "src/a.cc Long 12\n")
        self.assertIn("grew from 12 to 13", p)

    def test_a_listed_function_within_the_limit_must_leave_the_list(self):
        (p,) = self.problems({"Long": 10}, "src/a.cc Long 12\n")
        self.assertIn("remove it from the list", p)

    def test_a_listed_function_that_shrank_lowers_its_entry(self):
        (p,) = self.problems({"Long": 11}, "src/a.cc Long 12\n")
        self.assertIn("lower its entry to 11", p)

    def test_a_listed_function_that_is_gone_must_leave_the_list(self):
        (p,) = self.problems({"Other": 3}, "# comment\nsrc/a.cc Long 12\n")
        self.assertIn("allow.txt:2: src/a.cc Long not found", p)

    def test_a_malformed_line_names_file_and_line(self):
        root = self.tree({"Long": 3})
        path = self.allowlist(root, "src/a.cc Long\n")
        with self.assertRaises(SystemExit) as e:
            fl.check(fl.scan(root), path, limit=10)
        self.assertIn("allow.txt:1: expected 'path name lines'", str(e.exception))


if __name__ == "__main__":
    unittest.main()
