#!/usr/bin/env python3
"""Writes tests/errors/cli/NAME.args and NAME.err from the hand-written cases below.

Each case is (arguments after `csmp`, exit code, expected stderr lines). Run it after
changing a case here, never to capture what csmp prints: these are what it must print.
/tmp/csmp-cli is the folder the cases may name for outputs; a refused command line
must leave it absent (tests/unit/cli_golden_test.cpp, CommandLineErrors).
"""
import os

here = os.path.dirname(os.path.abspath(__file__))
D = 'tests/golden/decay.csmp'
P = 'tests/errors/cli/with_prepare.csmp'
BIG = 'is larger than the largest double, about 1.8E308'
METHODS = '(RKS RKSDP MILNE STIFF RKSFX RECT TRAPZ SIMP ADAMS)'
S360 = ('is beyond the largest System/360 short float (about 7.2E+75): --compat 360 cannot '
        'represent it')
NOTNUM = "csmp: error: --set expects NAME=VALUE with a number, got '{}'"

C = {
  'set_overflow': (f'run {D} --set K=1e400', 64,
                   [f'csmp: error: --set K=1e400: number out of range: 1E400 {BIG}']),
  'set_nan': (f'run {D} --set K=nan', 64, [NOTNUM.format('K=nan')]),
  'set_inf': (f'run {D} --set K=inf', 64, [NOTNUM.format('K=inf')]),
  'set_hex': (f'run {D} --set K=0x10', 64, [NOTNUM.format('K=0x10')]),
  'set_no_value': (f'run {D} --set K', 64, [NOTNUM.format('K')]),
  'set_empty_name': (f'run {D} --set =2', 64, [NOTNUM.format('=2')]),
  'set_fintim_negative': (f'run {D} --set FINTIM=-5', 64,
                          ['csmp: error: --set FINTIM=-5: TIMER FINTIM must be positive']),
  'set_prdel_zero': (f'run {D} --set PRDEL=0', 64,
                     ['csmp: error: --set PRDEL=0: TIMER PRDEL must be positive']),
  'set_delmin_zero': (f'run {D} --set DELMIN=0.0', 64,
                      ['csmp: error: --set DELMIN=0.0: TIMER DELMIN must be positive']),
  'set_unknown': (f'run {D} --set KK=2', 64,
                  ["csmp: error: --set KK: 'KK' is not a name of this deck",
                   "csmp: note: did you mean 'K'?"]),
  'set_unset_name': (f'run tests/errors/cli/unset_name.csmp --allow-unset --set KK=1', 64,
                     ["csmp: error: --set KK: 'KK' is never given a value: --set changes a PARAM, "
                      'CONST or INCON value or a TIMER value',
                      "tests/errors/cli/unset_name.csmp:2:21: warning: 'KK' is never given a value; "
                      'it is set to zero',
                      '    2 |    Y = INTGRL(1.0, -KK*Y)',
                      '      |                     ^']),
  'set_renamed_fintim': (f'run tests/errors/cli/renamed.csmp --set FINTIM=2', 64,
                         ["csmp: error: --set FINTIM: the deck's RENAME card calls FINTIM 'FIN': "
                          '--set FIN=VALUE']),
  'set_storage_array': (f'run tests/errors/cli/storage.csmp --set IC=2', 64,
                        ["csmp: error: --set IC: 'IC' is an array: --set gives one element, as "
                         '--set IC(1)=VALUE']),
  'set_computed': ('run tests/golden/euler.csmp --set RATE=1', 64,
                   ["csmp: error: --set RATE: 'RATE' is not a PARAM, CONST or INCON value "
                    '(the model computes it)']),
  'set_state': (f'run {D} --set Y=1', 64,
                ["csmp: error: --set Y: 'Y' is an integrator output (the model computes it); "
                 'set its initial condition instead']),
  'set_time': (f'run {D} --set TIME=1', 64,
               ["csmp: error: --set TIME: 'TIME' is the independent variable; TIMER values are "
                'set by their names']),
  'set_delmin_above_delmax': (f'run {D} --set DELMIN=1.0', 64,
                              ['csmp: error: --set DELMIN: TIMER DELMIN 1 is larger than DELMAX 0.5 (its '
                               'default, the smaller of PRDEL and OUTDEL): the solver needs '
                               'DELMIN <= DELMAX']),
  'relerr_negative': (f'run {D} --relerr -1', 64,
                      ['csmp: error: --relerr -1: an error bound must not be negative']),
  'abserr_negative': (f'run {D} --abserr -1e-6', 64,
                      ['csmp: error: --abserr -1e-6: an error bound must not be negative']),
  'relerr_not_number': (f'run {D} --relerr abc', 64, ['csmp: error: --relerr abc: not a number']),
  'relerr_overflow': (f'run {D} --relerr 1e999', 64,
                      [f'csmp: error: --relerr 1e999: number out of range: 1E999 {BIG}']),
  'both_bounds_zero': (f'run {D} --relerr 0 --abserr 0', 64,
                       ['csmp: error: --relerr 0 with --abserr 0 leaves no error bound at all; '
                        'give one of them a positive value']),
  'xy_malformed': (f'run {D} --plot /tmp/csmp-cli/p6 --xy Y -o /tmp/csmp-cli/d6.txt', 64,
                   ['csmp: error: --xy expects X,Y (two variable names) or X,Y,EQUAL (the same '
                    "scale on both axes), got 'Y'"]),
  'xy_param': (f'run {D} --plot /tmp/csmp-cli/p6 --xy Y,K -o /tmp/csmp-cli/d6.txt', 64,
               ["csmp: error: --xy Y,K: no run has both 'Y' and 'K' among its PREPARE or PRINT "
                'variables']),
  'xy_without_plot': (f'run {D} --xy TIME,Y', 64, ['csmp: error: --xy goes with --plot DIR']),
  'output_is_deck': (f'run {D} -o tests/golden/../golden/decay.csmp', 64,
                     ["csmp: error: -o 'tests/golden/../golden/decay.csmp' is the deck itself: "
                      'csmp will not write over its input']),
  'prepare_is_deck': (f'run {P} --prepare {P}', 64,
                      [f"csmp: error: the PREPARE file '{P}' is the deck itself: csmp will not "
                       'write over its input']),
  'unknown_subcommand': (f'frob {D}', 64,
                         ["csmp: error: unknown subcommand 'frob' (run, check, compare, plot, test, merge)"]),
  'misspelt_subcommand': (f'rnu {D}', 64,
                          ["csmp: error: unknown subcommand 'rnu' (run, check, compare, plot, test, merge)",
                           "csmp: note: did you mean 'run'?"]),
  'plot_not_prepare': (f'plot {D} /tmp/csmp-cli/plots', 65,
                       [f'{D}: error: not a PREPARE file (csmp run writes one for a deck with '
                        "PREPARE cards; its first line is '# csmp PREPARE file ...')"]),
  'unknown_method': (f'run {D} --method RKX', 64,
                     [f"csmp: error: unknown --method 'RKX' {METHODS}",
                      "csmp: note: did you mean 'RKS'?"]),
  'listing_with_csv': (f'run {D} --listing --format csv', 64,
                       ['csmp: error: --listing goes with the printed table, not --format csv']),
  'several_usage_errors': (f'run {D} --set K=nan --method RKX --relerr -2', 64,
                           [NOTNUM.format('K=nan'), f"csmp: error: unknown --method 'RKX' {METHODS}",
                            "csmp: note: did you mean 'RKS'?",
                            'csmp: error: --relerr -2: an error bound must not be negative']),
  'missing_deck': ('run tests/golden/no_such_deck.csmp', 74,
                   ["csmp: error: cannot read deck 'tests/golden/no_such_deck.csmp': No such file "
                    'or directory']),
  'check_empty_deck': ('check tests/errors/empty.csmp', 65,
                       ['tests/errors/empty.csmp: error: the deck has no statements']),
  'compare_missing': ('compare tests/compare/no_such_file tests/compare/two_runs.out', 74,
                      ["csmp: error: cannot read 'tests/compare/no_such_file': No such file or "
                       'directory']),
  'output_dir_missing': (f'run {D} -o /tmp/csmp-cli/none/out.txt', 74,
                         ["csmp: error: cannot write '/tmp/csmp-cli/none/out.txt': No such file "
                          'or directory']),
  'prepare_dir_missing': (f'run {P} --prepare /tmp/csmp-cli/none/p.prep', 74,
                          ["csmp: error: cannot write '/tmp/csmp-cli/none/p.prep': No such file or "
                           'directory']),
  'stdin_deck_error': ('run - < tests/errors/fintim_zero.csmp', 65,
                       ['<stdin>:3:7: error: TIMER FINTIM must be positive',
                        '    3 | TIMER FINTIM=0.0', '      |       ^']),
  'stdin_check_empty': ('check - < tests/errors/empty.csmp', 65,
                        ['<stdin>: error: the deck has no statements']),
  'set_overflow_sweep': ('run tests/golden/sweep.csmp --set K=2.0D999', 64,
                         [f'csmp: error: --set K=2.0D999: number out of range: 2.0D999 {BIG}']),
}

# More options, each with the faults that apply to it.
C.update({
  'set_fintim_overflow': (f'run {D} --set FINTIM=1e400', 64,
                          [f'csmp: error: --set FINTIM=1e400: number out of range: 1E400 {BIG}']),
  'set_fintim_underflow': (f'run {D} --set FINTIM=1e-400', 64,
                           ['csmp: warning: --set FINTIM=1e-400: number 1E-400 is smaller than the '
                            'smallest double, about 4.9E-324, and reads as 0',
                            'csmp: error: --set FINTIM=1e-400: TIMER FINTIM must be positive']),
  'set_fintim_zero': (f'run {D} --set FINTIM=0', 64,
                      ['csmp: error: --set FINTIM=0: TIMER FINTIM must be positive']),
  'set_fintim_not_number': (f'run {D} --set FINTIM=abc', 64, [NOTNUM.format('FINTIM=abc')]),
  'set_delt_negative': (f'run {D} --set DELT=-1', 64,
                        ['csmp: error: --set DELT=-1: TIMER DELT must be positive']),
  'set_outdel_zero': (f'run {D} --set OUTDEL=0', 64,
                      ['csmp: error: --set OUTDEL=0: TIMER OUTDEL must be positive']),
  'set_delmax_negative': (f'run {D} --set DELMAX=-1', 64,
                          ['csmp: error: --set DELMAX=-1: TIMER DELMAX must be positive']),
  'set_delmin_above_given_delmax': (f'run {D} --set DELMAX=0.01 --set DELMIN=0.1', 64,
                                    ['csmp: error: --set DELMIN: TIMER DELMIN 0.1 is larger than DELMAX 0.01: '
                                     'the solver needs DELMIN <= DELMAX']),
  'set_list': (f"run {D} --set 'K=(1,2)'", 64, [NOTNUM.format('K=(1,2)')]),
  'set_comma': (f'run {D} --set K=1,2', 64, [NOTNUM.format('K=1,2')]),
  'set_time_and_prdel': (f'run {D} --set TIME=1 --set PRDEL=0', 64,
                         ["csmp: error: --set TIME: 'TIME' is the independent variable; TIMER "
                          'values are set by their names',
                          'csmp: error: --set PRDEL=0: TIMER PRDEL must be positive']),
  'abserr_not_number': (f'run {D} --abserr abc', 64, ['csmp: error: --abserr abc: not a number']),
  'abserr_overflow': (f'run {D} --abserr 1e999', 64,
                      [f'csmp: error: --abserr 1e999: number out of range: 1E999 {BIG}']),
  'relerr_underflow': (f'run {D} --relerr 1e-400', 0,
                       ['csmp: warning: --relerr 1e-400: number 1E-400 is smaller than the '
                        'smallest double, about 4.9E-324, and reads as 0']),
  'relerr_underflow_no_bound': (f'run {D} --relerr 1e-400 --abserr 0', 64,
                                ['csmp: warning: --relerr 1e-400: number 1E-400 is smaller than '
                                 'the smallest double, about 4.9E-324, and reads as 0',
                                 'csmp: error: --relerr 0 with --abserr 0 leaves no error bound at '
                                 'all; give one of them a positive value']),
  'method_unsupported': (f'run {D} --method CENTRL', 64,
                         [f"csmp: error: unknown --method 'CENTRL' {METHODS}"]),
  'xy_unknown_variable': (f'run {D} --xy TIME,YY --plot /tmp/csmp-cli/p', 64,
                          ["csmp: error: --xy TIME,YY: no run has both 'TIME' and 'YY' among its "
                           'PREPARE or PRINT variables']),
  'output_is_directory': (f'run {D} -o /tmp', 74,
                          ["csmp: error: cannot write '/tmp': Is a directory"]),
  'output_dir_missing_json': (f'run {D} --stats --format json -o /tmp/csmp-cli/none/o.json', 74,
                              ["csmp: error: cannot write '/tmp/csmp-cli/none/o.json': No such "
                               'file or directory']),
  'deck_is_directory': ('run /tmp', 74, ["csmp: error: cannot read deck '/tmp': it is a directory"]),
  'check_deck_is_directory': ('check /tmp', 74,
                              ["csmp: error: cannot read deck '/tmp': it is a directory"]),
  'deck_dev_null': ('run /dev/null', 65, ['/dev/null: error: the deck has no statements']),
  'check_missing_deck': ('check tests/golden/no_such_deck.csmp', 74,
                         ["csmp: error: cannot read deck 'tests/golden/no_such_deck.csmp': No such "
                          'file or directory']),
  'compare_deck_not_table': (f'compare {D} tests/compare/two_runs.out', 65,
                             [f"{D}:1:1: error: no table found: no header line 'TIME name...' with "
                              'rows under it',
                              '    1 | TITLE EXPONENTIAL DECAY, Y = 2 EXP(-K T)', '      | ^']),
  'compare_missing_actual': ('compare tests/compare/two_runs.out tests/compare/no_such_file', 74,
                             ["csmp: error: cannot read 'tests/compare/no_such_file': No such file "
                              'or directory']),
  'plot_missing_file': ('plot tests/no_such.prep /tmp/csmp-cli/p', 74,
                        ["csmp: error: cannot read 'tests/no_such.prep': No such file or directory"]),
  'test_bad_filter': ("test --filter '(' tests/golden", 64,
                      ["csmp: error: --filter '(': Mismatched '(' and ')' in regular expression"]),
  'stdin_param_overflow': ('run - < tests/errors/param_overflow.csmp', 65,
                           [f'<stdin>:2:9: error: number out of range: 1.0E400 {BIG}',
                            '    2 | PARAM K=1.0E400', '      |         ^']),
  'compare_bad_number': ('compare tests/compare/bad_number.out tests/compare/one_run.out', 65,
                         ["tests/compare/bad_number.out:5:22: error: '.8825O' is not a number",
                          '    5 |        .250000       .8825O      -.44125',
                          '      |                      ^']),
  'compare_csv_short_record': ('compare tests/compare/bad.csv tests/compare/one_run.out', 65,
                               ['tests/compare/bad.csv:3:11: error: record has 3 fields, the header '
                                'on line 1 has 4', '    3 | 1,0.5,0.25', '      |           ^']),
  # One error for a malformed '# run' line: the blocks after it are not read.
  'plot_bad_run_line': ('plot tests/errors/cli/bad_run_line.prep /tmp/csmp-cli/p', 65,
                        ["tests/errors/cli/bad_run_line.prep:4:1: error: expected '# run N of M' "
                         'in the PREPARE file', '    4 | # run x of 1', '      | ^']),
})

# Errors found while the options are read (src/cli/usage_errors.cpp): csmp's words, not
# CLI11's, exit 64.
C.update({
  'no_subcommand': ('', 64, ['csmp: error: a subcommand is required: run, check, compare, plot, test or merge',
                             "csmp: note: 'csmp --help' lists the options"]),
  'option_before_subcommand': ('--bogus', 64,
                               ["csmp: error: unknown option '--bogus' for 'csmp': a subcommand comes "
                                'first (run, check, compare, plot, test, merge)']),
  'run_no_deck': ('run', 64, ['csmp: error: DECK is missing: csmp run DECK [options]']),
  'plot_no_file': ('plot', 64, ['csmp: error: FILE is missing: csmp plot FILE.prep DIR [--xy X,Y]']),
  'compare_one_file': (f'compare {D}', 64,
                       ['csmp: error: ACTUAL is missing: csmp compare EXPECTED ACTUAL '
                        '[--digits N | --rtol X] [--atol X]']),
  'unknown_option': (f'run {D} --formt csv', 64,
                     ["csmp: error: unknown option '--formt' for 'csmp run'",
                      "csmp: note: did you mean '--format'?"]),
  'two_decks': (f'run {D} {D}', 64,
                [f"csmp: error: unexpected argument '{D}' for 'csmp run': csmp run DECK [options]"]),
  'option_without_value': (f'run {D} --set', 64, ['csmp: error: option --set needs a value']),
  'check_has_no_set': (f'check {D} --set K=2', 64,
                       ["csmp: error: unknown option '--set' for 'csmp check'"]),
  'format_unknown': (f'run {D} --format jsn', 64,
                     ["csmp: error: --format: 'jsn' is not one of table, csv, json (did you mean "
                      "'json'?)"]),
  'compare_digits_zero': (f'compare {D} {D} --digits 0', 64,
                          ["csmp: error: --digits: must be a whole number from 1 to 17, not '0'"]),
  'compare_digits_and_rtol': (f'compare {D} {D} --rtol 0.1 --digits 3', 64,
                              ['csmp: error: --digits and --rtol cannot be given together']),
  'compare_rtol_negative': (f'compare {D} {D} --rtol -1', 64,
                            ['csmp: error: --rtol: must be greater than zero, not -1']),
  'compare_atol_not_number': (f'compare {D} {D} --atol abc', 64,
                              ["csmp: error: --atol: 'abc' is not a number"]),
  'test_jobs_zero': ('test -j 0', 64,
                     ["csmp: error: --jobs: must be a whole number from 1 to 256, not '0'"]),
  'test_timeout_zero': ('test --timeout 0', 64,
                        ['csmp: error: --timeout: must be greater than zero, not 0']),
  'method_empty': (f"run {D} --method ''", 64, ["csmp: error: --method: needs a value, not ''"]),
  'relerr_empty': (f"run {D} --relerr ''", 64, ["csmp: error: --relerr: needs a value, not ''"]),
})

# Checked before any run or deck starts.
C.update({
  'prepare_is_directory': (f'run {P} --prepare /tmp', 74,
                           ["csmp: error: cannot write '/tmp': it is a directory"]),
  'prepare_same_as_output': (f'run {P} -o /tmp/csmp-cli/x.txt --prepare /tmp/csmp-cli/../csmp-cli/x.txt',
                             64, ["csmp: error: -o and --prepare name the same file "
                                  "'/tmp/csmp-cli/x.txt': the table and the PREPARE file need one "
                                  'each']),
  'gnuplot_without_plot': (f'run {D} --gnuplot /usr/bin/gnuplot', 64,
                           ['csmp: error: --gnuplot goes with --plot DIR']),
  'test_junit_unwritable': ('test --junit /tmp/csmp-cli/none/j.xml tests/golden', 74,
                            ["csmp: error: cannot write '/tmp/csmp-cli/none/j.xml': No such file "
                             'or directory']),
  'test_missing_path': ('test tests/no_such_dir', 74,
                        ["csmp: error: cannot read 'tests/no_such_dir': No such file or directory"]),
  'check_delmin_above_delmax': ('check tests/errors/delmin_above_delmax.csmp', 65,
                                ['tests/errors/delmin_above_delmax.csmp:3:19: error: TIMER DELMIN 1 '
                                 'is larger than DELMAX 0.01 (its default, the smaller of PRDEL and '
                                 'OUTDEL): the solver needs DELMIN <= DELMAX',
                                 '    3 | TIMER FINTIM=1.0, DELMIN=1.0', '      |                   ^']),
  'method_misspelt': (f'run {D} --method rkf', 64,
                      [f"csmp: error: unknown --method 'rkf' {METHODS}",
                       "csmp: note: did you mean 'RKS'?"]),
  'set_subscript_on_scalar': (f"run {D} --set 'K(2)=1'", 64,
                              ["csmp: error: --set K(2): 'K' is not an array: --set K=VALUE"]),
  'set_prdel_too_small': (f'run {D} --set PRDEL=1e-9', 64,
                          ['csmp: error: --set PRDEL: FINTIM 10 with PRDEL 1e-09 and OUTDEL 1e-09 '
                           'asks for more than 10000000 output times (1e+10)']),
  'relerr_zero_with_card_abserr_zero': ('run tests/errors/cli/abserr_zero.csmp --relerr 0', 64,
                                        ["csmp: error: --relerr 0 with the deck's ABSERR 0 of 'Y' "
                                         "leaves 'Y' no error bound (ABSERR + RELERR*|Y| is zero): "
                                         'give one of them a positive value']),
  'compat_fintim_beyond_short_float': (
      'run tests/errors/timer_fintim_huge.csmp --compat 360', 65,
      [f'tests/errors/timer_fintim_huge.csmp:3:7: error: FINTIM = 1e+300 {S360}',
       '    3 | TIMER FINTIM=1.0E300', '      |       ^']),
  'compat_data_and_constant_beyond_short_float': (
      'run tests/errors/cli/compat_big.csmp --compat 360', 65,
      [f"tests/errors/cli/compat_big.csmp:2:7: error: 'K' = 1e+100 {S360}",
       '    2 | PARAM K=1.0E100', '      |       ^',
       f'tests/errors/cli/compat_big.csmp:3:25: error: the constant 1e+80 {S360}',
       '    3 |    Y = INTGRL(1.0, -Y + 1.0E80*K*0.0)', '      |                         ^']),
  'compat_set_beyond_short_float': (f'run {D} --compat 360 --set K=1E80', 64,
                                    [f'csmp: error: --set K = 1e+80 {S360}']),
  # The deck's PRDEL is fine: the command line's FINTIM makes the output times too many,
  # so the error is the command line's.
  'set_fintim_too_many_output_times': (
      f'run {D} --set FINTIM=1E80', 64,
      ['csmp: error: --set FINTIM: FINTIM 1e+80 with PRDEL 0.5 and OUTDEL 0.5 asks for more '
       'than 10000000 output times (2e+80)']),
  'set_twice': (f'run {D} --set K=1 --set k=2', 64,
                ['csmp: error: --set gives K twice (K=1 and k=2): give it once, or sweep it with '
                 '--sweep K=v1,v2 for one run per value']),
})

for name, (args, code, lines) in C.items():
  open(os.path.join(here, name + '.args'), 'w').write(args + '\n')
  open(os.path.join(here, name + '.err'), 'w').write(f'exit: {code}\n' + ''.join(l + '\n' for l in lines))
