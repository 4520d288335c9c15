//! Builtins added for MATLAB compatibility: cell arrays of strings, string
//! functions, text-to-number conversion, statistics, polyfit/nthroot/magic,
//! operator functions, struct functions and regexprep.
//!
//! Every expected string is GNU Octave 7's standard output for the same
//! snippet (`octave --no-gui -q`), except the cases marked where MATLAB and
//! Octave differ: those follow MATLAB, as odelab does.

use odelab::session::eval_to_string;

#[path = "support/session_check.rs"]
mod session_check;
use session_check::{check, run_all};

/// An error must happen, after `expected` was printed.
fn check_fails(src: &str, expected: &str) {
    let (out, err) = eval_to_string(src);
    assert!(err.is_some(), "expected an error for {src:?}, got {out:?}");
    assert_eq!(out, expected, "output before the error of {src:?}");
}

/// strcmp/strcmpi with cells, upper/lower of cells and char matrices, strcat with cells, sort of a cellstr, strtrim.
#[test]
fn cell_arrays_of_strings() {
    run_all(
        "cell_arrays_of_strings",
        &[
            (r#"strcmp('abc', {'abc', 'x'})"#, "ans =\n\n  1  0\n\n"),
            (r#"strcmp({'a'; 'b'}, 'a')"#, "ans =\n\n  1\n  0\n\n"),
            (r#"strcmp({'a', 'b'}, {'a', 'c'})"#, "ans =\n\n  1  0\n\n"),
            (r#"strcmp({'a'}, {'a', 'c'})"#, "ans =\n\n  1  0\n\n"),
            (r#"strcmp({'a', 1}, 'a')"#, "ans =\n\n  1  0\n\n"),
            (r#"strcmp(1, 1)"#, "ans = 0\n"),
            (r#"strcmp(['ab'; 'cd'], 'abcd')"#, "ans = 0\n"),
            (r#"strcmp('', '')"#, "ans = 1\n"),
            (r#"strcmp('', [])"#, "ans = 0\n"),
            (r#"strcmp('abc', 'abc')"#, "ans = 1\n"),
            (r#"strcmp('abc', 'abd')"#, "ans = 0\n"),
            (r#"strcmpi({'ABC', 'x'}, 'abc')"#, "ans =\n\n  1  0\n\n"),
            (r#"strcmpi('Hello', 'hELLO')"#, "ans = 1\n"),
            (r#"c = {'x', 'y', 'x'}; n = sum(strcmp(c, 'x'))"#, "n = 2\n"),
            (r#"upper({'ab', 'c'})"#, "ans =\n{\n  [1,1] = AB\n  [1,2] = C\n}\n\n"),
            (r#"lower({'AB'})"#, "ans =\n{\n  [1,1] = ab\n}\n\n"),
            (r#"upper(['ab'; 'cd'])"#, "ans =\n\nAB\nCD\n\n"),
            (r#"upper('MiXeD 1')"#, "ans = MIXED 1\n"),
            (r#"upper(5)"#, "ans = 5\n"),
            (r#"x = upper({})"#, "x = {}(0x0)\n"),
            (r#"strcat({'a'}, 'b')"#, "ans =\n{\n  [1,1] = ab\n}\n\n"),
            (r#"strcat({'a ', 'b'}, 'x ')"#, "ans =\n{\n  [1,1] = a x\n  [1,2] = bx\n}\n\n"),
            (r#"strcat('a ', 'b ', 'c')"#, "ans = abc\n"),
            (r#"strcat({'a', 'b'}, {'c', 'd'})"#, "ans =\n{\n  [1,1] = ac\n  [1,2] = bd\n}\n\n"),
            (r#"strcat(['a '; 'b '], 'x')"#, "ans =\n\nax\nbx\n\n"),
            (r#"strcat('file', '.txt')"#, "ans = file.txt\n"),
            (r#"sort({'b', 'a'})"#, "ans =\n{\n  [1,1] = a\n  [1,2] = b\n}\n\n"),
            (r#"[s, i] = sort({'b'; 'a'; 'c'; 'a'})"#, "s =\n{\n  [1,1] = a\n  [2,1] = a\n  [3,1] = b\n  [4,1] = c\n}\n\ni =\n\n   2\n   4\n   1\n   3\n\n"),
            (r#"sort({'b', 'a', 'B', 'ab', ''}, 'descend')"#, "ans =\n{\n  [1,1] = b\n  [1,2] = ab\n  [1,3] = a\n  [1,4] = B\n  [1,5] = \n}\n\n"),
            (r#"sort({'b', 'a'; 'c', 'a'})"#, "ans =\n{\n  [1,1] = b\n  [2,1] = c\n  [1,2] = a\n  [2,2] = a\n}\n\n"),
            (r#"strtrim({' a ', 'b  '})"#, "ans =\n{\n  [1,1] = a\n  [1,2] = b\n}\n\n"),
            (r#"strtrim(sprintf(' \t x y \n'))"#, "ans = x y\n"),
        ],
        check,
    );
}

/// strrep (overlapping matches), strfind, strsplit, strjoin, blanks, isspace, fliplr/flipud/flip.
#[test]
fn string_functions() {
    run_all(
        "string_functions",
        &[
            (r#"strrep('hello', 'l', 'L')"#, "ans = heLLo\n"),
            (r#"strrep('aaa', 'aa', 'X')"#, "ans = XX\n"),
            (r#"strrep('abc 2 def 22 ghi 222 jkl 2222', '22', '*')"#, "ans = abc 2 def * ghi ** jkl ***\n"),
            (r#"strrep({'aa', 'ba'}, 'a', 'c')"#, "ans =\n{\n  [1,1] = cc\n  [1,2] = bc\n}\n\n"),
            (r#"strrep('abc', '', 'x')"#, "ans = abc\n"),
            (r#"strrep('abc', 'b', '')"#, "ans = ac\n"),
            (r#"strfind('abcbc', 'bc')"#, "ans =\n\n   2   4\n\n"),
            (r#"strfind('aaa', 'aa')"#, "ans =\n\n   1   2\n\n"),
            (r#"x = strfind('abc', 'x')"#, "x = [](0x0)\n"),
            (r#"x = strfind('ab', 'abc')"#, "x = [](0x0)\n"),
            (r#"strfind({'abc', 'bcb'}, 'b')"#, "ans =\n{\n  [1,1] = 2\n  [1,2] =\n\n     1   3\n\n}\n\n"),
            (r#"strsplit('a,b', ',')"#, "ans =\n{\n  [1,1] = a\n  [1,2] = b\n}\n\n"),
            (r#"strsplit('a b  c')"#, "ans =\n{\n  [1,1] = a\n  [1,2] = b\n  [1,3] = c\n}\n\n"),
            (r#"strsplit('a,,b', ',')"#, "ans =\n{\n  [1,1] = a\n  [1,2] = b\n}\n\n"),
            (r#"strsplit(',a,', ',')"#, "ans =\n{\n  [1,1] = \n  [1,2] = a\n  [1,3] = \n}\n\n"),
            (r#"strsplit('a-b_c', {'-', '_'})"#, "ans =\n{\n  [1,1] = a\n  [1,2] = b\n  [1,3] = c\n}\n\n"),
            (r#"strsplit('abc', '')"#, "ans =\n{\n  [1,1] = abc\n}\n\n"),
            (r#"x = strsplit(sprintf('a\tb'), '\t')"#, "x =\n{\n  [1,1] = a\n  [1,2] = b\n}\n\n"),
            (r#"strsplit('a,,b', ',', 'CollapseDelimiters', false)"#, "ans =\n{\n  [1,1] = a\n  [1,2] = \n  [1,3] = b\n}\n\n"),
            (r#"[c, m] = strsplit('a, b,c', {',', ', '})"#, "c =\n{\n  [1,1] = a\n  [1,2] =  b\n  [1,3] = c\n}\n\nm =\n{\n  [1,1] = ,\n  [1,2] = ,\n}\n\n"),
            (r#"strjoin({'a', 'b'}, ', ')"#, "ans = a, b\n"),
            (r#"strjoin({'a', 'b', 'c'})"#, "ans = a b c\n"),
            (r#"x = strjoin({'a', 'b'}, '\n')"#, "x = a\nb\n"),
            (r#"strjoin({'x', 'y', 'z'}, {'+', '='})"#, "ans = x+y=z\n"),
            (r#"blanks(3)"#, "ans =    \n"),
            (r#"x = ['[' blanks(2) ']']"#, "x = [  ]\n"),
            (r#"size(blanks(4))"#, "ans =\n\n   1   4\n\n"),
            (r#"isspace('a b')"#, "ans =\n\n  0  1  0\n\n"),
            (r#"isspace(5)"#, "ans = 0\n"),
            (r#"isspace(['a '; ' b'])"#, "ans =\n\n  0  1\n  1  0\n\n"),
            (r#"x = isspace(sprintf('a\tb\nc'))"#, "x =\n\n  0  1  0  1  0\n\n"),
            (r#"fliplr('abc')"#, "ans = cba\n"),
            (r#"fliplr([1 2; 3 4])"#, "ans =\n\n   2   1\n   4   3\n\n"),
            (r#"flipud([1 2; 3 4])"#, "ans =\n\n   3   4\n   1   2\n\n"),
            (r#"fliplr({1, 'a'})"#, "ans =\n{\n  [1,1] = a\n  [1,2] = 1\n}\n\n"),
            (r#"flipud([1 2 3])"#, "ans =\n\n   1   2   3\n\n"),
            (r#"fliplr(ones(0, 3))"#, "ans = [](0x3)\n"),
            (r#"flip([1 2 3])"#, "ans =\n\n   3   2   1\n\n"),
            (r#"flip([1 2; 3 4])"#, "ans =\n\n   3   4\n   1   2\n\n"),
            (r#"flip([1 2; 3 4], 2)"#, "ans =\n\n   2   1\n   4   3\n\n"),
            (r#"fliplr([1+2i 3])"#, "ans =\n\n   3 + 0i   1 + 2i\n\n"),
        ],
        check,
    );
}

/// str2double (NaN for non-numbers, cells), str2num (matrix literals, not evaluated), int2str.
#[test]
fn text_to_numbers() {
    run_all(
        "text_to_numbers",
        &[
            (r#"str2double('3.5')"#, "ans = 3.5000\n"),
            (r#"str2double(' -1e3 ')"#, "ans = -1000\n"),
            (r#"str2double('abc')"#, "ans = NaN\n"),
            (
                r#"str2double({'1', 'x', '2.5'})"#,
                "ans =\n\n   1.0000      NaN   2.5000\n\n",
            ),
            (r#"str2double('Inf')"#, "ans = Inf\n"),
            (r#"str2double('-inf')"#, "ans = -Inf\n"),
            (r#"str2double('nan')"#, "ans = NaN\n"),
            (r#"str2double('1+2i')"#, "ans =  1 + 2i\n"),
            (r#"str2double('2i')"#, "ans =  0 + 2i\n"),
            (r#"str2double('1,000')"#, "ans = 1000\n"),
            (r#"str2double('1 2')"#, "ans = NaN\n"),
            (r#"str2double(5)"#, "ans = NaN\n"),
            (r#"str2double('')"#, "ans = NaN\n"),
            (r#"str2double(['1'; '2'])"#, "ans =\n\n   1\n   2\n\n"),
            (r#"str2double('.5')"#, "ans = 0.5000\n"),
            (r#"str2double('5.')"#, "ans = 5\n"),
            (r#"str2double('+3')"#, "ans = 3\n"),
            (r#"str2double('1e')"#, "ans = NaN\n"),
            (r#"str2double({'1', 2})"#, "ans =\n\n     1   NaN\n\n"),
            (r#"str2double('-i')"#, "ans =  0 - 1i\n"),
            (r#"str2double('1 + 2i')"#, "ans =  1 + 2i\n"),
            (r#"str2num('[1 2]')"#, "ans =\n\n   1   2\n\n"),
            (r#"str2num('1 2; 3 4')"#, "ans =\n\n   1   2\n   3   4\n\n"),
            (r#"str2num('3.5')"#, "ans = 3.5000\n"),
            (r#"str2num('[1, 2, 3]')"#, "ans =\n\n   1   2   3\n\n"),
            (r#"str2num('-1 +2')"#, "ans =\n\n  -1   2\n\n"),
            (r#"str2num('1 - 2')"#, "ans = -1\n"),
            (r#"[x, ok] = str2num('abc')"#, "x = [](0x0)\nok = 0\n"),
            (r#"x = str2num('')"#, "x = [](0x0)\n"),
            (r#"str2num('[1 2;3 4]')"#, "ans =\n\n   1   2\n   3   4\n\n"),
            (
                r#"str2num('Inf NaN -Inf')"#,
                "ans =\n\n   Inf   NaN  -Inf\n\n",
            ),
            (r#"str2num('2*pi')"#, "ans = 6.2832\n"),
            (r#"str2num('2^-1 -2^2')"#, "ans =\n\n   0.5000  -4.0000\n\n"),
            (r#"str2num('(1 -2) 3')"#, "ans =\n\n  -1   3\n\n"),
            (r#"[x, ok] = str2num('[1 2; 3]')"#, "x = [](0x0)\nok = 0\n"),
            (r#"[x, ok] = str2num('7')"#, "x = 7\nok = 1\n"),
            (r#"int2str(2.7)"#, "ans = 3\n"),
            (r#"int2str(-2.5)"#, "ans = -3\n"),
            (r#"int2str(NaN)"#, "ans = NaN\n"),
            (r#"x = int2str([])"#, "x = \n"),
            (r#"int2str(1e6)"#, "ans = 1000000\n"),
            // MATLAB: int2str of a char converts its codes (Octave returns the char unchanged).
            (r#"int2str('a')"#, "ans = 97\n"),
        ],
        check,
    );
}

/// median, mode, var, std along the default or a given dimension.
#[test]
fn statistics() {
    run_all(
        "statistics",
        &[
            (r#"median([3 1 2])"#, "ans = 2\n"),
            (r#"median([3 1 2 4])"#, "ans = 2.5000\n"),
            (r#"median([1 2; 3 4; 5 7])"#, "ans =\n\n   3   4\n\n"),
            (r#"median([1 NaN 3])"#, "ans = NaN\n"),
            (
                r#"median([1 2; 3 4], 2)"#,
                "ans =\n\n   1.5000\n   3.5000\n\n",
            ),
            (r#"median([-Inf Inf 1])"#, "ans = 1\n"),
            (r#"std([1 2 3 4])"#, "ans = 1.2910\n"),
            (r#"var([1 2 3 4])"#, "ans = 1.6667\n"),
            (r#"std([1 2 3 4], 1)"#, "ans = 1.1180\n"),
            (r#"var([1 2; 3 5])"#, "ans =\n\n   2.0000   4.5000\n\n"),
            (
                r#"var([1 2; 3 5], 0, 2)"#,
                "ans =\n\n   0.5000\n   2.0000\n\n",
            ),
            (
                r#"var([1 2; 3 5], 1, 2)"#,
                "ans =\n\n   0.2500\n   1.0000\n\n",
            ),
            (r#"var(5)"#, "ans = 0\n"),
            (r#"std([])"#, "ans = NaN\n"),
            (r#"var([])"#, "ans = NaN\n"),
            (r#"var(zeros(0, 3))"#, "ans =\n\n   NaN   NaN   NaN\n\n"),
            (r#"var([1+2i 3])"#, "ans = 4\n"),
            (r#"std([1 2 NaN])"#, "ans = NaN\n"),
            (r#"std([2 4 4 4 5 5 7 9], 1)"#, "ans = 2\n"),
            (r#"var([1 2 3 4]')"#, "ans = 1.6667\n"),
            (
                r#"std([1 2; 3 5], [], 2)"#,
                "ans =\n\n   0.7071\n   1.4142\n\n",
            ),
            (r#"mode([1 2 2 3 3])"#, "ans = 2\n"),
            (r#"mode([1 2; 1 3; 2 3])"#, "ans =\n\n   1   3\n\n"),
            (r#"[m, f] = mode([4 4 1 1 5])"#, "m = 1\nf = 2\n"),
            (r#"mode([NaN NaN 1])"#, "ans = 1\n"),
            (r#"mode([1 2 2], 2)"#, "ans = 2\n"),
            (r#"mode([3 1 2])"#, "ans = 1\n"),
            // MATLAB gives NaN for empty input; Octave 7 errors for median([]) and returns [](1x0) for mode([]).
            (r#"median([])"#, "ans = NaN\n"),
            (r#"mode([])"#, "ans = NaN\n"),
            // MATLAB accepts 'all' (R2018b and later); Octave 7 errors.
            (r#"median([5 3 1 4], 'all')"#, "ans = 3.5000\n"),
        ],
        check,
    );
}

/// polyfit, nthroot, magic.
#[test]
fn polyfit_nthroot_magic() {
    run_all(
        "polyfit_nthroot_magic",
        &[
            (r#"p = polyfit(0:3, [1 3 5 7], 1); fprintf('%.6f\n', p)"#, "2.000000\n1.000000\n"),
            (r#"p = polyfit([0 1 2], [1 2 4], 2); fprintf('%.4f\n', p)"#, "0.5000\n0.5000\n1.0000\n"),
            (r#"p = polyfit(1:5, [2.1 3.9 6.2 7.8 10.1], 1); fprintf('%.4f\n', p)"#, "1.9900\n0.0500\n"),
            (r#"x = 0:0.5:3; p = polyfit(x, 3*x.^2 - 2*x + 1, 2); fprintf('%.4f\n', p)"#, "3.0000\n-2.0000\n1.0000\n"),
            (r#"p = polyfit([1 2 3], [2 4 6]', 1); size(p)"#, "ans =\n\n   1   2\n\n"),
            (r#"x = linspace(0, 1, 11); y = exp(x); p = polyfit(x, y, 3); fprintf('%.5f\n', p)"#, "0.27917\n0.42292\n1.01616\n0.99952\n"),
            (r#"nthroot(-8, 3)"#, "ans = -2\n"),
            (r#"nthroot([8 -27 16], 3)"#, "ans =\n\n   2.0000  -3.0000   2.5198\n\n"),
            (r#"nthroot(16, 4)"#, "ans = 2\n"),
            (r#"nthroot(2, 2)"#, "ans = 1.4142\n"),
            (r#"nthroot(8, -3)"#, "ans = 0.5000\n"),
            (r#"nthroot(0, 3)"#, "ans = 0\n"),
            (r#"nthroot(Inf, 3)"#, "ans = Inf\n"),
            (r#"nthroot(-Inf, 3)"#, "ans = -Inf\n"),
            (r#"nthroot(-32, 5)"#, "ans = -2\n"),
            (r#"magic(3)"#, "ans =\n\n   8   1   6\n   3   5   7\n   4   9   2\n\n"),
            (r#"magic(4)"#, "ans =\n\n   16    2    3   13\n    5   11   10    8\n    9    7    6   12\n    4   14   15    1\n\n"),
            (r#"magic(5)"#, "ans =\n\n   17   24    1    8   15\n   23    5    7   14   16\n    4    6   13   20   22\n   10   12   19   21    3\n   11   18   25    2    9\n\n"),
            (r#"magic(6)"#, "ans =\n\n   35    1    6   26   19   24\n    3   32    7   21   23   25\n   31    9    2   22   27   20\n    8   28   33   17   10   15\n   30    5   34   12   14   16\n    4   36   29   13   18   11\n\n"),
            (r#"magic(2)"#, "ans =\n\n   4   3\n   1   2\n\n"),
            (r#"magic(1)"#, "ans = 1\n"),
            (r#"x = magic(0)"#, "x = [](0x0)\n"),
            (r#"magic(8)"#, "ans =\n\n   64    2    3   61   60    6    7   57\n    9   55   54   12   13   51   50   16\n   17   47   46   20   21   43   42   24\n   40   26   27   37   36   30   31   33\n   32   34   35   29   28   38   39   25\n   41   23   22   44   45   19   18   48\n   49   15   14   52   53   11   10   56\n    8   58   59    5    4   62   63    1\n\n"),
            (r#"magic(10)"#, "ans =\n\n    92    99     1     8    15    67    74    51    58    40\n    98    80     7    14    16    73    55    57    64    41\n     4    81    88    20    22    54    56    63    70    47\n    85    87    19    21     3    60    62    69    71    28\n    86    93    25     2     9    61    68    75    52    34\n    17    24    76    83    90    42    49    26    33    65\n    23     5    82    89    91    48    30    32    39    66\n    79     6    13    95    97    29    31    38    45    72\n    10    12    94    96    78    35    37    44    46    53\n    11    18   100    77    84    36    43    50    27    59\n\n"),
            (r#"sum(magic(10))"#, "ans =\n\n   505   505   505   505   505   505   505   505   505   505\n\n"),
            (r#"sum(magic(7), 2)'"#, "ans =\n\n   175   175   175   175   175   175   175\n\n"),
            (r#"A = magic(4); trace(A)"#, "ans = 34\n"),
            // MATLAB corrects the power with a Newton step, so exact roots come out exact;
            // Octave prints 3.0000 (its cbrt gives 3.0000000000000004).
            (r#"nthroot(27, 3)"#, "ans = 3\n"),
            (r#"nthroot(64, 3)"#, "ans = 4\n"),
        ],
        check,
    );
}

/// plus, minus, times, ..., and, or, not, xor as functions and as handles.
#[test]
fn operator_functions() {
    run_all(
        "operator_functions",
        &[
            (r#"f = @plus; f(1, 2)"#, "ans = 3\n"),
            (r#"plus(1, 2)"#, "ans = 3\n"),
            (r#"minus([1 2], 1)"#, "ans =\n\n   0   1\n\n"),
            (r#"times([1 2], [3 4])"#, "ans =\n\n   3   8\n\n"),
            (r#"rdivide(1, 4)"#, "ans = 0.2500\n"),
            (r#"ldivide(4, 1)"#, "ans = 0.2500\n"),
            (r#"mtimes([1 2], [3; 4])"#, "ans = 11\n"),
            (r#"mrdivide(6, 3)"#, "ans = 2\n"),
            (r#"mldivide([2 0; 0 4], [2; 4])"#, "ans =\n\n   1\n   1\n\n"),
            (r#"power(2, 3)"#, "ans = 8\n"),
            (
                r#"mpower([1 1; 0 1], 3)"#,
                "ans =\n\n   1   3\n   0   1\n\n",
            ),
            (r#"uminus(3)"#, "ans = -3\n"),
            (r#"uplus(-3)"#, "ans = -3\n"),
            (r#"eq(1, [1 2])"#, "ans =\n\n  1  0\n\n"),
            (r#"ne(1, [1 2])"#, "ans =\n\n  0  1\n\n"),
            (r#"lt(1, 2)"#, "ans = 1\n"),
            (r#"le(2, 2)"#, "ans = 1\n"),
            (r#"gt([1 3], 2)"#, "ans =\n\n  0  1\n\n"),
            (r#"ge([1 3], 2)"#, "ans =\n\n  0  1\n\n"),
            (r#"and(1, 0)"#, "ans = 0\n"),
            (r#"or([1 0], [0 0])"#, "ans =\n\n  1  0\n\n"),
            (r#"not([1 0])"#, "ans =\n\n  0  1\n\n"),
            (r#"xor(true, [true false])"#, "ans =\n\n  0  1\n\n"),
            (r#"cellfun(@plus, {1, 2}, {3, 4})"#, "ans =\n\n   4   6\n\n"),
            (r#"arrayfun(@times, [1 2], [3 4])"#, "ans =\n\n   3   8\n\n"),
            (
                r#"cellfun(@upper, {'ab', 'c'}, 'UniformOutput', false)"#,
                "ans =\n{\n  [1,1] = AB\n  [1,2] = C\n}\n\n",
            ),
            (r#"feval(@minus, 10, 4)"#, "ans = 6\n"),
            (r#"f = @power; f([1 2 3], 2)"#, "ans =\n\n   1   4   9\n\n"),
        ],
        check,
    );
}

/// struct2cell, getfield, setfield, orderfields.
#[test]
fn struct_functions() {
    run_all(
        "struct_functions",
        &[
            (r#"s.x = 1; s.y = 'a'; struct2cell(s)"#, "ans =\n{\n  [1,1] = 1\n  [2,1] = a\n}\n\n"),
            (r#"s = struct(); c = struct2cell(s)"#, "c = {}(0x1)\n"),
            (r#"s.a = 1; t = setfield(s, 'b', 2)"#, "t =\n\n  scalar structure containing the fields:\n\n    a = 1\n    b = 2\n\n"),
            (r#"s.a = 1; t = setfield(s, 'a', 'z')"#, "t =\n\n  scalar structure containing the fields:\n\n    a = z\n\n"),
            (r#"s.a.b = 1; getfield(s, 'a')"#, "ans =\n\n  scalar structure containing the fields:\n\n    b = 1\n\n"),
            (r#"s.a.b = 1; getfield(s, 'a', 'b')"#, "ans = 1\n"),
            (r#"s.a.b = 1; t = setfield(s, 'a', 'c', 5)"#, "t =\n\n  scalar structure containing the fields:\n\n    a =\n\n      scalar structure containing the fields:\n\n        b = 1\n        c = 5\n\n\n"),
            (r#"s = struct(); t = setfield(s, 'x', {1})"#, "t =\n\n  scalar structure containing the fields:\n\n    x =\n    {\n      [1,1] = 1\n    }\n\n\n"),
            (r#"s.b = 1; s.a = 2; s.C = 3; t = orderfields(s)"#, "t =\n\n  scalar structure containing the fields:\n\n    C = 3\n    a = 2\n    b = 1\n\n"),
            (r#"s.b = 1; s.a = 2; [t, p] = orderfields(s)"#, "t =\n\n  scalar structure containing the fields:\n\n    a = 2\n    b = 1\n\np =\n\n   2\n   1\n\n"),
            (r#"s.b = 1; s.a = 2; t = orderfields(s, {'b', 'a'})"#, "t =\n\n  scalar structure containing the fields:\n\n    b = 1\n    a = 2\n\n"),
            (r#"s.b = 1; s.a = 2; t = orderfields(s, [2 1])"#, "t =\n\n  scalar structure containing the fields:\n\n    a = 2\n    b = 1\n\n"),
            (r#"s = struct('m', 2, 'k', 8); c = struct2cell(s); c{2}"#, "ans = 8\n"),
        ],
        check,
    );
}

/// regexprep: classes, groups and $N, quantifiers, options, cells.
#[test]
fn regexprep() {
    run_all(
        "regexprep",
        &[
            (r#"regexprep('abc', 'b', 'X')"#, "ans = aXc\n"),
            (
                r#"regexprep('hello world', 'o', '0')"#,
                "ans = hell0 w0rld\n",
            ),
            (r#"regexprep('a1b22c333', '\d+', '#')"#, "ans = a#b#c#\n"),
            (
                r#"regexprep('  many   spaces  ', '\s+', ' ')"#,
                "ans =  many spaces \n",
            ),
            (
                r#"regexprep('John Smith', '(\w+) (\w+)', '$2, $1')"#,
                "ans = Smith, John\n",
            ),
            (r#"regexprep('abc', 'x*', '-')"#, "ans = abc\n"),
            (r#"regexprep('Hello', 'l', 'L', 'once')"#, "ans = HeLlo\n"),
            (
                r#"regexprep('ABC abc', 'b', '_', 'ignorecase')"#,
                "ans = A_C a_c\n",
            ),
            (
                r#"regexprep({'cat', 'hat'}, '^.', 'X')"#,
                "ans =\n{\n  [1,1] = Xat\n  [1,2] = Xat\n}\n\n",
            ),
            (r#"regexprep('aaa', 'a*?', 'X')"#, "ans = aaa\n"),
            (r#"regexprep('abcabc', 'a|c', '')"#, "ans = bb\n"),
            (
                r#"regexprep('x=1, y=22', '(\w)=(\d+)', '$1:$2')"#,
                "ans = x:1, y:22\n",
            ),
            (r#"regexprep('a.b.c', '\.', '\n')"#, "ans = a\nb\nc\n"),
            (
                r#"regexprep('price 5$', '\$', ' dollars')"#,
                "ans = price 5 dollars\n",
            ),
            (r#"regexprep('abc', '[^b]', '*')"#, "ans = *b*\n"),
            (
                r#"regexprep('the cat sat', '\<(\w)', '<$1>')"#,
                "ans = <t>he <c>at <s>at\n",
            ),
            (r#"regexprep('aaaa', 'a{2}', 'b')"#, "ans = bb\n"),
            (r#"regexprep('aaaaa', 'a{2,3}', 'b')"#, "ans = bb\n"),
            (r#"regexprep('abc', '(?:a|b)+', 'Z')"#, "ans = Zc\n"),
            (r#"regexprep('tab', 'b', '\t|')"#, "ans = ta\t|\n"),
            (r#"regexprep('a-b', '[a-z]', '$0$0')"#, "ans = aa-bb\n"),
            (r#"regexprep('abc', '', '-')"#, "ans = abc\n"),
            (
                r#"regexprep('Hello World', '[A-Z]', '_')"#,
                "ans = _ello _orld\n",
            ),
            (r#"regexprep('x', 'x', '\$1')"#, "ans = $1\n"),
            (
                r#"regexprep('2024-01-15', '(\d+)-(\d+)-(\d+)', '$3/$2/$1')"#,
                "ans = 15/01/2024\n",
            ),
            (
                r#"regexprep('aXbXc', 'x', '-', 'ignorecase', 'once')"#,
                "ans = a-bXc\n",
            ),
            (r#"regexprep('foo.m', '\.m$', '.txt')"#, "ans = foo.txt\n"),
            (r#"regexprep('abc', {'a', 'b'}, {'1', '2'})"#, "ans = 12c\n"),
            (
                r#"regexprep('word word', '(w)(o)', '$2$1')"#,
                "ans = owrd owrd\n",
            ),
            (
                r#"regexprep('abc', 'x*', '-', 'emptymatch')"#,
                "ans = -a-b-c-\n",
            ),
            (r#"regexprep('aXbXc', 'x*', '-', 'once')"#, "ans = aXbXc\n"),
            (r#"regexprep('a(b)c', '\(b\)', '[b]')"#, "ans = a[b]c\n"),
            (r#"regexprep('a]b', '[]]', '!')"#, "ans = a!b\n"),
            (
                r#"regexprep('3.14 and 2.71', '(\d)\.(\d+)', '$2.$1')"#,
                "ans = 14.3 and 71.2\n",
            ),
            (
                r#"regexprep('AbC', '[a-z]', '.', 'ignorecase')"#,
                "ans = ...\n",
            ),
            (r#"regexprep('ab', 'a{,2}', 'x')"#, "ans = ab\n"),
            (r#"regexprep('a{b}', '{b}', 'c')"#, "ans = ac\n"),
            (
                r#"regexprep('one two', '(\w+)$', '[$1]')"#,
                "ans = one [two]\n",
            ),
            (r#"regexprep('aaa', '^a', 'b')"#, "ans = baa\n"),
            (
                r#"regexprep(sprintf('l1\nl2'), '^l', 'L')"#,
                "ans = L1\nl2\n",
            ),
        ],
        check,
    );
}

/// Misuse that MATLAB and Octave reject: an error (odelab's own wording,
/// naming the function), after whatever was printed before it.
#[test]
fn errors() {
    run_all(
        "errors",
        &[
            (r#"strcmp({'a', 'b'}, {'a'; 'b'})"#, ""),
            (r#"sort({'b', 1})"#, ""),
            (r#"x = 1, nthroot(-16, 4)"#, "x = 1\n"),
            (r#"nthroot(8, 0)"#, ""),
            (r#"polyfit(1:3, 1:4, 1)"#, ""),
            (r#"s.a = 1; getfield(s, 'b')"#, ""),
            (r#"struct2cell(5)"#, ""),
            (r#"setfield(5, 'a', 1)"#, ""),
            (r#"strsplit(5)"#, ""),
            (r#"strjoin('abc')"#, ""),
            (r#"strrep(1, 'a', 'b')"#, ""),
            (r#"str2num(5)"#, ""),
            (r#"median({1})"#, ""),
            (r#"var([1 2 3], 2)"#, ""),
            (r#"disp(1); strcat({'a', 'b'}, {'c'; 'd'})"#, "1\n"),
            (r#"regexprep('a', '(', 'x')"#, ""),
            (r#"regexprep('a', '[a', 'x')"#, ""),
            (r#"blanks(-1)"#, ""),
            (r#"orderfields(5)"#, ""),
        ],
        check_fails,
    );
}

/// logspace, sub2ind and ind2sub (GNU Octave 7's output).
#[test]
fn log_spacing_and_index_conversion() {
    run_all(
        "index conversion",
        &[
            ("logspace(0, 2, 3)", "ans =\n\n     1    10   100\n\n"),
            (
                "x = logspace(0, pi, 3)",
                "x =\n\n   1.0000   1.7725   3.1416\n\n",
            ),
            ("size(logspace(1, 2))", "ans =\n\n    1   50\n\n"),
            (
                "[r, c] = ind2sub([3 4], [5 12])",
                "r =\n\n   2   3\n\nc =\n\n   2   4\n\n",
            ),
            (
                "[r, c] = ind2sub([2 3 4], [7 24])",
                "r =\n\n   1   2\n\nc =\n\n    4   12\n\n",
            ),
            ("sub2ind([3 4], [2 3], [2 4])", "ans =\n\n    5   12\n\n"),
            ("sub2ind([2 3 4], 2, 3, 4)", "ans = 24\n"),
            ("ind2sub([3 4], 7)", "ans = 7\n"),
        ],
        check,
    );
    check_fails("sub2ind([3 4], 4, 1)", "");
    check_fails("ind2sub([3 4], 13)", "");
    check_fails("ind2sub([3 -4], 1)", "");
    // Sizes whose product overflows an index are refused, not wrapped.
    check_fails("sub2ind([1e15 1e15 1e15], 1, 1, 1)", "");
    check_fails("ind2sub([1e15 1e15], 5)", "");
}

/// num2str of complex values, with and without a precision (GNU Octave 7).
#[test]
fn num2str_of_complex_values() {
    run_all(
        "complex num2str",
        &[
            (
                "num2str([0.4135 1.099+0.1617i], 4)",
                "ans = 0.4135+0i               1.099+0.1617i\n",
            ),
            ("num2str(1+2i)", "ans = 1+2i\n"),
            ("num2str([1+2i 3-4i])", "ans = 1+2i   3-4i\n"),
            ("num2str(0.5+0.25i, 3)", "ans = 0.5+0.25i\n"),
            (
                "num2str([1.5+2i; 3-4.25i])",
                "ans =\n\n1.5+2i   \n  3-4.25i\n\n",
            ),
        ],
        check,
    );
}

/// contains/startsWith/endsWith: startsWith and endsWith against Octave 7
/// (`startsWith('Hello','he','IgnoreCase',true)` is 1, the cell case
/// below); contains is MATLAB's (Octave 7 has none), worked by hand.
#[test]
fn text_tests_contains_starts_with_ends_with() {
    run_all(
        "text_tests",
        &[
            (
                r#"startsWith('Hello', 'he', 'IgnoreCase', true)"#,
                "ans = 1\n",
            ),
            (r#"startsWith('Hello', 'he')"#, "ans = 0\n"),
            (
                r#"startsWith({'abc', 'xbc'}, {'x', 'a'})"#,
                "ans =\n\n  1  1\n\n",
            ),
            (
                r#"endsWith({'abc', 'xbc'; 'q', 'c'}, {'bc'})"#,
                "ans =\n\n  1  1\n  0  0\n\n",
            ),
            (r#"contains('hello world', 'o w')"#, "ans = 1\n"),
            (r#"contains('hello world', 'O W')"#, "ans = 0\n"),
            (
                r#"contains('hello world', 'O W', 'IgnoreCase', 1)"#,
                "ans = 1\n",
            ),
            (
                r#"contains({'abc', 'XYZ'; 'q', 'zz'}, {'b', 'z'})"#,
                "ans =\n\n  1  0\n  0  1\n\n",
            ),
            (r#"contains('abc', '')"#, "ans = 1\n"),
            (r#"startsWith('', 'a')"#, "ans = 0\n"),
        ],
        check,
    );
    check_fails("contains('abc', 3)", "");
    check_fails("contains('abc', 'b', 'Case', true)", "");
}
