#!/usr/bin/env python3
"""Writes tests/errors/NAME.err from the hand-written expectations below.

Each expectation is (line, column, severity, message) for a diagnostic, with notes
after it; the card and caret lines are laid out as docs/user-guide.md describes
(`%5d | card` and a caret under the column; a note on the same card as its error
shows no card). Run it after changing an expectation here, never to capture what
csmp prints: these are what it must print.
"""
import os

here = os.path.dirname(os.path.abspath(__file__))

E = {
  'undefined_name': [(4, 27, 'error', "undefined variable 'THETAD'", [(4, 27, "did you mean 'THETA0'?")])],
  'unknown_statement': [(5, 1, 'error', "unknown statement 'PRNT'", [(5, 1, "did you mean 'PRINT'?")])],
  'missing_operand': [(2, 24, 'error', 'expected expression', [])],
  'missing_paren': [(2, 16, 'error', "expected ',' or ')'", [])],
  'algebraic_loop': [(2, 4, 'error', 'algebraic loop in DYNAMIC: A, B',
                      [(2, 4, "'A' (line 2) needs 'B'"), (3, 4, "'B' (line 3) needs 'A'")])],
  'computed_twice': [(3, 4, 'error', "'X' is computed twice in DYNAMIC", [(2, 4, 'first computed here')])],
  'unknown_function': [(2, 8, 'error', "unknown function 'SQTR'", [(2, 8, "did you mean 'SQRT'?")])],
  'argument_count': [(2, 8, 'error', "'ATAN2' takes 2 arguments, not 1", [])],
  'integrator_in_expression': [(2, 12, 'error', 'INTGRL must be the whole right-hand side of its '
                                'statement, as in Y = INTGRL(IC, RATE)', [])],
  'assign_system_name': [(2, 4, 'error', "'TIME' is a system variable and cannot be assigned", [])],
  'no_fintim': [(4, 1, 'error', 'FINTIM is not set; a TIMER card must give FINTIM', [])],
  'unknown_method': [(4, 8, 'error', "unknown integration method 'RKF'", [(4, 8, "did you mean 'RKS'?")])],
  'relerr_not_state': [(5, 8, 'error', "RELERR names 'X', which is not an integrator output",
                        [(5, 8, "did you mean 'Y'?")])],
  'print_unknown': [(5, 10, 'error', "PRINT names unknown variable 'YDTO'", [(5, 10, "did you mean 'YDOT'?")])],
  'out_of_sequence': [(4, 1, 'error', 'statement out of sequence: INITIAL cannot follow DYNAMIC',
                       [(2, 1, 'DYNAMIC begins here')])],
  'finish_unknown_name': [(4, 8, 'error', "FINISH names unknown variable 'YY'",
                          [(4, 8, "did you mean 'Y'?")])],
  'two_param_lists': [(2, 21, 'error', "only one multi-valued data item is allowed per END block; "
                       "'A' has a list too", [(2, 7, "the list of 'A' is here")])],
  'non_ascii': [(2, 24, 'error', 'invalid byte 0xC3 in card: CSMP decks are ASCII text', [])],
  'initial_reads_dynamic': [(3, 13, 'error', "INITIAL reads 'V', which is computed only in DYNAMIC",
                             [(5, 4, "'V' is computed here")])],
  'timer_not_positive': [(3, 19, 'error', 'TIMER PRDEL must be positive', [])],
  'missing_equals': [(3, 14, 'error', "expected '=' after 'FINTIM'", [])],
  'trailing_text': [(5, 9, 'error', 'expected end of statement', [])],
  'several_errors': [(2, 12, 'error', 'expected expression', []),
                     (3, 21, 'error', "undefined variable 'Z'", [(3, 21, "did you mean 'Y'?")]),
                     (5, 8, 'error', "unknown integration method 'RKZ'", [(5, 8, "did you mean 'RKS'?")])],
  'fortran_compile_error': [(7, 18, 'error', 'statement number 20 is not defined in RATE', []),
                            (7, 22, 'error', 'statement number 20 is not defined in RATE', [])],
  'fortran_arity': [(2, 20, 'error', "FUNCTION 'RATE' takes 2 arguments, not 1",
                     [(6, 7, "'RATE' is defined here")])],
  'data_after_end': [(5, 7, 'error', "'Q' is first given a value after END; run 1 has no value for it", [])],
  'page_unknown_option': [(5, 6, 'error', "unknown PAGE option 'XYPLT'; expected GROUP, XYPLOT, "
                           "SHADE, CONTOUR, MERGE, NTAB, WIDTH=w, HEIGHT=h or, after XYPLOT, "
                           "variable names", [(5, 6, "did you mean 'XYPLOT'?")])],
  'page_drawn_differently': [(6, 1, 'warning', 'with PAGE XYPLOT the first variable of a list goes '
                              'across the page and the others are plotted against it; a single '
                              'variable is plotted against TIME instead', []),
                             (7, 14, 'warning', 'PAGE HEIGHT=1.0 inches is 6 lines; the plot is '
                              'drawn 11 lines (the limits are 11 to 101)', [])],
  'debug_in_initial': [(3, 4, 'error', 'CALL DEBUG belongs in DYNAMIC, not INITIAL: it dumps the '
                        'variables at the integration steps', [])],
  'subscript_bounds': [(4, 10, 'error', "subscript 4 is outside the bounds of 'A', 1 to 3",
                        [(2, 9, "'A' is declared here")])],
  'implicit_unclosed': [(2, 4, 'error', "no statement after this IMPL computes 'F' before the "
                         "integrator at line 4: the third argument of IMPL names the last "
                         "statement of its loop, and the loop holds ordinary statements only", [])],
  'zhold_loop': [(2, 4, 'error', 'algebraic loop in DYNAMIC: X, Z',
                  [(2, 4, "'X' (line 2) needs 'Z'"), (3, 4, "'Z' (line 3) needs 'X'")])],
  'jump_out_of_block': [(4, 32, 'error', 'statement number 20 is not defined in this NOSORT '
                         'section: a jump cannot leave its block', [])],
  'do_not_closed': [(5, 7, 'error', 'DO loop not closed: statement number 10 is not in this '
                     'NOSORT section', [])],
  'label_twice': [(4, 4, 'error', 'statement number 10 is defined twice', [(3, 4, 'first defined here')])],
  'macro_argument_count': [(5, 9, 'error', "MACRO 'LAG' takes 2 arguments, not 3",
                            [(1, 9, "'LAG' is defined here")]),
                           (6, 13, 'error', "MACRO 'LAG' has 1 output, not 2",
                            [(1, 9, "'LAG' is defined here")])],
  'macro_body_error': [(2, 19, 'error', "undefined variable 'TC'",
                        [(2, 19, "did you mean 'T'?"),
                         (6, 8, "in expansion of macro 'LAG' called here"),
                         (10, 9, "in expansion of macro 'LAG2' called here")])],
  'macro_recursive': [(5, 12, 'error', "recursive use of MACRO 'FA': FA -> FB -> FA",
                       [(1, 9, 'a macro may use other macros, but not itself'),
                        (2, 8, "in expansion of macro 'FB' called here"),
                        (7, 8, "in expansion of macro 'FA' called here")])],
  'macro_out_of_sequence': [(3, 1, 'error', 'statement out of sequence: MACRO definitions must '
                             'precede all structure statements',
                             [(2, 4, 'the first structure statement is here')])],
  'macro_no_endmac': [(3, 1, 'error', "MACRO 'LAG' is not closed: ENDMAC expected before this card",
                       [(1, 9, "MACRO 'LAG' begins here")])],
  'continue_first_run': [(4, 1, 'error', 'a CONTINUE card continues the run before it, so it may '
                          "only follow END; in the model, FORTRAN's CONTINUE belongs in a NOSORT "
                          'section, a PROCEDURE or TERMINAL', [])],
  'write_format_missing': [(4, 15, 'error', 'FORMAT statement 20 is not in this NOSORT section: '
                            'a WRITE needs its FORMAT in the same block', [])],
  'write_bad_unit': [(4, 13, 'error', 'WRITE to unit 5: the model can write only unit 6, the '
                      'printed listing', [])],
  'write_unknown_item': [(5, 22, 'error', "undefined variable 'XDOT2'",
                          [(5, 22, "did you mean 'XDOT'?")])],
  'dimension_in_model': [(3, 7, 'error', 'DIMENSION in the model: CSMP declares arrays on a '
                          'STORAGE card (STORAGE A(10)); DIMENSION belongs to the FORTRAN '
                          'subprograms after STOP', [])],
  'format_bad_edit': [(4, 17, 'error', "unknown or unsupported edit descriptor 'Q'", [])],
  'sorted_variable_store': [(5, 6, 'error', "a variable subscript on the left of a sorted "
                             "statement: the sort cannot tell which element of 'A' it computes; "
                             "put the statement in a NOSORT section or a PROCEDURE", [])],
  # Run-time errors (exit 1): I = 1 + IFIX(TIME) is 4 from TIME 3 on (RECT evaluates
  # at 0, 0.5, ..., 3), and I = 4 in TERMINAL; A has 3 elements.
  'store_out_of_bounds': [(10, 1, 'error', "run 1: simulation failed at TIME = 3: subscript 4 "
                           "of 'A' is outside its bounds, 1 to 3",
                           [(7, 7, "in 'A(I)'")])],
  'terminal_store_bounds': [(9, 1, 'error', "run 1: TERMINAL failed: subscript 4 of 'A' is "
                             "outside its bounds, 1 to 3", [(7, 4, "in 'A(I)'")])],
  # F = X*X + 1 > X for every X: no root, so INITIAL stops after 100 iterations.
  'implicit_initial_fails': [(8, 1, 'error', "run 1: INITIAL failed: the implicit loop of 'X' "
                              "(IMPL at line 3: X, F) did not converge to the error bound 1e-06 "
                              "in 100 iterations", [(3, 4, "in implicit loop of 'X'")])],
  'rename_not_system': [(1, 19, 'error', "'X' is not a system variable; RENAME renames TIME, DELT, "
                         "DELMIN, FINTIM, PRDEL, OUTDEL and DELMAX", []),
                        (1, 31, 'error', "'DELT' is the name of a system variable; RENAME needs a "
                         "name the deck does not use otherwise", [])],
  'rename_twice': [(2, 8, 'error', "'TIME' is renamed twice", [(1, 8, 'first renamed here')])],
  'rename_used_name': [(1, 24, 'error', "'DISP' is already the new name of TIME",
                        [(1, 13, 'renamed here')]),
                       (1, 36, 'error', "'A' is a STORAGE array in this deck; RENAME needs a name "
                        "the deck does not use otherwise", [(2, 9, 'declared here')])],
  'rename_position': [(3, 1, 'error', 'RENAME must come before every other statement but TITLE: '
                       'the new names hold from the first card of the deck',
                       [(2, 1, 'the first other statement is here')])],
  'rename_timer_old_name': [(4, 7, 'warning', "unknown TIMER variable 'FINTIM' is ignored",
                             [(1, 8, "RENAME calls FINTIM 'FIN' here")]),
                            (5, 1, 'error', 'FIN is not set; a TIMER card must give FIN', [])],
  's360_cards': [(2, 1, 'warning', "DECK has no effect: S/360 CSMP's translation control card "
                  "acts on the FORTRAN program its translator made of the model, and csmp runs "
                  "the model without making one", []),
                 (3, 1, 'error', 'OVERLAY is not supported: S/360 CSMP lists it among the data '
                  'statements, beside FUNCTION and TABLE, but the manual text available gives '
                  'neither its form nor what it does',
                  [(3, 1, 'a FUNCTION card after END gives a table new points for the runs '
                    'that follow')]),
                 (4, 1, 'error', 'MEMORY is not supported: it reserves memory storage for '
                  'user-written S/360 CSMP functions, and the manual text available does not say '
                  'how the simulator hands that storage to the FORTRAN function', []),
                 (5, 1, 'error', 'HISTORY is not supported: it reserves history storage for '
                  'user-written S/360 CSMP functions, and the manual text available does not say '
                  'how the simulator hands that storage to the FORTRAN function', []),
                 (6, 1, 'error', "COMMON is not supported in the model: csmp keeps the model's "
                  'variables out of FORTRAN COMMON; pass them to a subprogram as arguments '
                  '(docs/fortran.md, COMMON)', []),
                 (7, 1, 'error', "COMMON is not supported in the model: csmp keeps the model's "
                  'variables out of FORTRAN COMMON; pass them to a subprogram as arguments '
                  '(docs/fortran.md, COMMON)', []),
                 (8, 1, 'error', 'DATA ... ENDDATA is not supported: the manual text available '
                  'names these S/360 CSMP cards but not what the cards between them hold', [])],
  'rerun_terminal': [(4, 9, 'error', 'not supported yet: CALL RERUN (a TERMINAL that starts another '
                      'run)', [])],
  'rerun_dynamic': [(3, 9, 'error', 'CALL RERUN can only be used in TERMINAL', [])],
  # Issue 11: every bad input located before anything runs.
  'param_overflow': [(2, 9, 'error', "number out of range: 1.0E400 is larger than the largest double, about 1.8E308", [])],
  'param_underflow': [(2, 9, 'warning', "number 1.0E-400 is smaller than the smallest double, "
                       "about 4.9E-324, and reads as 0", [])],
  'timer_overflow': [(3, 14, 'error', "number out of range: 1.0E400 is larger than the largest double, about 1.8E308", [])],
  'literal_overflow': [(2, 21, 'error', "number out of range: 1.0E999 is larger than the largest double, about 1.8E308", [])],
  'incon_overflow_list': [(2, 15, 'error', "number out of range: 2.0D400 is larger than the largest double, about 1.8E308", [])],
  'delmin_above_delmax': [(3, 19, 'error', "TIMER DELMIN 1 is larger than DELMAX 0.01 (its "
                           "default, the smaller of PRDEL and OUTDEL): the solver needs "
                           "DELMIN <= DELMAX", [])],
  'delmin_above_given_delmax': [(3, 32, 'error', "TIMER DELMIN 0.1 is larger than DELMAX 0.01: "
                                 "the solver needs DELMIN <= DELMAX", [])],
  'fintim_zero': [(3, 7, 'error', 'TIMER FINTIM must be positive', [])],
  'bom_bad_timer': [(3, 7, 'error', 'TIMER FINTIM must be positive', [])],
  'title_utf8_error': [(4, 19, 'error', 'TIMER PRDEL must be positive', [])],
  'columns_73_80': [(2, 73, 'warning', "columns 73-80 hold '+ 12.0', which is ignored: CSMP reads "
                     "a statement from columns 1-72 only (73-80 are the sequence field); continue "
                     "a long statement with '...'", []),
                    (3, 21, 'error', "undefined variable 'Q'", [(3, 21, "did you mean 'Z'?")])],
  'intgrl_one_argument': [(2, 8, 'error', "'INTGRL' takes 2 arguments (IC, RATE), or 3 for an "
                           "array integrator (IC, RATE, N), not 1", [])],
  'call_unclosed': [(2, 27, 'error', "expected ',' or ')'", [])],
  'errors_in_deck_order': [(2, 21, 'error', "undefined variable 'Q'", [(2, 21, "did you mean 'Y'?")]),
                           (3, 12, 'error', 'expected expression', [])],
}
# Decks whose whole expected stderr is one line without a card.
WHOLE = {
  'empty': 'tests/errors/empty.csmp: error: the deck has no statements',
  'only_comments': 'tests/errors/only_comments.csmp: error: the deck has no statements',
}
EXIT = {'store_out_of_bounds': 1, 'terminal_store_bounds': 1,
        'implicit_initial_fails': 1, 'page_drawn_differently': 0,
        'param_underflow': 0}  # the others: deck errors, exit 65


# -- catalogue: every card type with the faults that apply to it --
# Warnings (exit 0) and runs refused or failed at run time (exit 1) are in EXIT below.
E.update({
  'structure_initial_twice': [
    (4, 1, 'error', 'statement out of sequence: INITIAL cannot follow INITIAL',
     [(2, 1, 'INITIAL begins here')]),
  ],
  'structure_dynamic_after_terminal': [
    (5, 1, 'error', 'statement out of sequence: DYNAMIC cannot follow TERMINAL',
     [(3, 1, 'TERMINAL begins here')]),
  ],
  'structure_card_after_endjob': [
    (7, 4, 'warning', 'statements after ENDJOB are ignored',
     []),
  ],
  'structure_model_after_end': [
    (5, 4, 'error', 'only data and control cards may follow END: a rerun cannot change '
                    'the model',
     [(4, 1, 'the first END is here')]),
  ],
  'structure_endmac_alone': [
    (3, 1, 'error', 'ENDMAC without a MACRO card before it',
     []),
  ],
  'structure_endpro_alone': [
    (3, 1, 'error', 'ENDPRO without PROCEDURE',
     []),
  ],
  'procedure_unclosed': [
    (7, 1, 'error', 'PROCEDURE without ENDPRO before this statement',
     [(3, 1, 'the PROCEDURE begins here')]),
  ],
  'nosort_undefined_label': [
    (4, 29, 'error', 'statement number 30 is not defined in this NOSORT section: a jump '
                    'cannot leave its block',
     []),
  ],
  'macro_defined_twice': [
    (5, 9, 'error', "MACRO 'TWICE' is defined twice",
     [(2, 9, 'first defined here')]),
  ],
  'macro_builtin_name': [
    (2, 9, 'error', "a MACRO cannot be named 'SQRT', the name of a built-in function",
     []),
  ],
  'macro_output_not_computed': [
    (2, 7, 'error', "output 'Y' of MACRO 'LAG' is not computed in its body",
     []),
  ],
  'macro_duplicate_parameter': [
    (2, 16, 'error', "'X' appears twice in the label of MACRO 'ADD'",
     []),
  ],
  'param_no_value': [
    (2, 9, 'error', 'expected number',
     []),
  ],
  'param_name_value': [
    (2, 9, 'error', 'expected number',
     []),
  ],
  'param_empty': [
    (2, 6, 'error', 'expected NAME=value',
     []),
  ],
  'param_computed_name': [
    (3, 4, 'warning', "'K' is given on PARAM at line 2 and computed here at line 3; the "
                    'computed value is used',
     [(2, 7, "'K' is given here")]),
  ],
  'param_integrator_output': [
    (3, 4, 'warning', "'Y' is given on PARAM at line 2 and computed here at line 3; the "
                    'computed value is used',
     [(2, 7, "'Y' is given here")]),
  ],
  'param_system_name': [
    (2, 7, 'error', "'TIME' is a system variable and cannot be given on PARAM",
     []),
  ],
  'param_list_unclosed': [
    (2, 18, 'error', "expected ',' or ')'",
     []),
  ],
  'param_list_empty': [
    (2, 10, 'error', 'expected number',
     []),
  ],
  'param_repeat_zero': [
    (2, 15, 'error', 'a repeat count must be at least 1',
     []),
  ],
  'param_two_values': [
    (2, 13, 'error', 'expected end of statement',
     []),
  ],
  'const_overflow': [
    (2, 10, 'error', 'number out of range: 3.0E309 is larger than the largest double, '
                    'about 1.8E308',
     []),
  ],
  'param_in_initial_assigned': [
    (4, 4, 'warning', "'K' is given on PARAM at line 2 and computed here at line 4; the "
                    'computed value is used',
     [(2, 7, "'K' is given here")]),
  ],
  'timer_unknown_name': [
    (3, 19, 'warning', "unknown TIMER variable 'PRDLE' is ignored",
     [(3, 19, "did you mean 'PRDEL'?")]),
  ],
  'timer_empty': [
    (3, 6, 'error', 'expected NAME=value',
     []),
  ],
  'timer_no_value': [
    (3, 14, 'error', 'expected number',
     []),
  ],
  'timer_name_value': [
    (3, 14, 'error', 'expected number',
     []),
  ],
  'timer_negative_delt': [
    (3, 19, 'error', 'TIMER DELT must be positive',
     []),
  ],
  'timer_outdel_zero': [
    (3, 19, 'error', 'TIMER OUTDEL must be positive',
     []),
  ],
  'timer_delmax_negative': [
    (3, 19, 'error', 'TIMER DELMAX must be positive',
     []),
  ],
  'timer_too_many_points': [
    (3, 21, 'error', 'FINTIM 10000 with PRDEL 1e-06 and OUTDEL 1e-06 asks for more '
                     'than 10000000 output times (1e+10)',
     []),
  ],
  'timer_too_many_steps': [
    (4, 32, 'error', 'FINTIM 1000 with DELT 1e-07 asks for more than 1000000000 '
                     'fixed steps (1e+10)',
     []),
  ],
  'timer_list': [
    (3, 7, 'error', "TIMER takes one value for 'FINTIM'",
     []),
  ],
  'timer_in_model_assigned': [
    (3, 4, 'error', "'FINTIM' is a system variable and cannot be assigned",
     []),
  ],
  'timer_overflow_delt': [
    (3, 24, 'error', 'number out of range: 1.0D309 is larger than the largest double, '
                    'about 1.8E308',
     []),
  ],
  'timer_underflow_prdel': [
    (3, 19, 'error', 'TIMER PRDEL must be positive',
     []),
    (3, 25, 'warning', 'number 1.0E-400 is smaller than the smallest double, about 4.9E-324, '
                    'and reads as 0',
     []),
  ],
  'method_two_names': [
    (3, 11, 'error', 'expected end of statement',
     []),
  ],
  'method_centrl': [
    (3, 8, 'error', 'not supported yet: METHOD CENTRL',
     []),
  ],
  'relerr_negative': [
    (4, 8, 'error', "RELERR for 'Y' must not be negative",
     []),
  ],
  'abserr_negative': [
    (4, 8, 'error', "ABSERR for 'Y' must not be negative",
     []),
  ],
  'abserr_unknown_name': [
    (4, 8, 'error', "ABSERR names 'Z', which is not an integrator output",
     [(4, 8, "did you mean 'Y'?")]),
  ],
  'relerr_no_value': [
    (4, 9, 'error', "expected '=' after 'Y'",
     []),
  ],
  'relerr_empty': [
    (4, 7, 'error', 'expected NAME=value',
     []),
  ],
  'relerr_element_bounds': [
    (11, 10, 'error', "subscript 4 is outside the bounds of 'C', 1 to 3",
     [(2, 9, "'C' is declared here")]),
  ],
  'relerr_overflow': [
    (4, 10, 'error', 'number out of range: 1.0E999 is larger than the largest double, '
                    'about 1.8E308',
     []),
  ],
  'relerr_list': [
    (4, 8, 'error', "RELERR takes one value for 'Y'",
     []),
  ],
  'print_empty': [
    (4, 6, 'error', 'expected name',
     []),
  ],
  'print_element_bounds': [
    (6, 12, 'error', "subscript 5 is outside the bounds of 'A', 1 to 3",
     [(2, 9, "'A' is declared here")]),
  ],
  'prtplt_unknown': [
    (4, 8, 'error', "PRTPLT names unknown variable 'YY'",
     [(4, 8, "did you mean 'Y'?")]),
  ],
  'prtplt_bad_scale': [
    (4, 8, 'error', "bad PRTPLT scale for 'Y': the lower limit 2 is not below the upper limit 1",
     []),
  ],
  'prtplt_unclosed': [
    (5, 11, 'error', "expected ',' or ')'",
     []),
  ],
  'prtplt_empty': [
    (4, 7, 'error', 'expected name',
     []),
  ],
  'output_unknown': [
    (4, 11, 'error', "OUTPUT names unknown variable 'W'",
     [(4, 11, "did you mean 'Y'?")]),
  ],
  'output_empty': [
    (4, 7, 'error', 'expected name',
     []),
  ],
  'output_too_many': [
    (6, 53, 'error', 'an OUTPUT card lists at most 55 variables',
     []),
  ],
  'page_width_out_of_range': [
    (5, 6, 'warning', 'PAGE WIDTH=30.0 inches is 300 print positions; the plot is drawn 101 '
                    'print positions (the limits are 11 to 101)',
     []),
  ],
  'page_width_no_value': [
    (5, 6, 'error', 'PAGE WIDTH needs a size: inches (WIDTH=7.0, 10 print positions to '
                    'the inch) or a whole number of print positions from 11 to 101',
     []),
  ],
  'range_unknown': [
    (4, 10, 'error', "RANGE names unknown variable 'YD'",
     [(4, 10, "did you mean 'Y'?")]),
  ],
  'range_empty': [
    (4, 6, 'error', 'expected name',
     []),
  ],
  'label_too_many': [
    (10, 1, 'error', 'more than 5 LABEL cards: a run has at most 5 heading lines',
     []),
  ],
  'prepare_unknown': [
    (4, 12, 'error', "PREPARE names unknown variable 'YY'",
     [(4, 12, "did you mean 'Y'?")]),
  ],
  'prepare_empty': [
    (4, 8, 'error', 'expected name',
     []),
  ],
  'function_odd_count': [
    (2, 1, 'error', 'FUNCTION TAB has an odd number of values (5): it needs x, y pairs',
     []),
  ],
  'function_x_decreasing': [
    (2, 1, 'error', 'FUNCTION TAB: x must increase, but point 3 has x = 1 after 2',
     []),
  ],
  'function_one_point': [
    (2, 1, 'error', 'FUNCTION TAB needs at least 2 points, not 1',
     []),
  ],
  'function_empty': [
    (2, 14, 'error', 'expected number',
     []),
  ],
  'function_overflow': [
    (2, 27, 'error', 'number out of range: 1.0E500 is larger than the largest double, '
                    'about 1.8E308',
     []),
  ],
  'afgen_unknown_table': [
    (2, 26, 'error', "no FUNCTION card gives the table 'TBA'",
     []),
  ],
  'afgen_table_misspelt': [
    (3, 26, 'error', "no FUNCTION card gives the table 'TBA'",
     [(3, 26, "did you mean 'TAB'?")]),
  ],
  'afgen_one_argument': [
    (3, 20, 'error', "'AFGEN' takes 2 arguments, not 1",
     []),
  ],
  'afgen_expression_as_table': [
    (3, 26, 'error', "the first argument of 'AFGEN' must be the name of a FUNCTION table",
     []),
  ],
  'nlfgen_two_points': [
    (3, 27, 'error', 'NLFGEN needs at least 3 points, but FUNCTION TAB has 2',
     [(2, 1, 'FUNCTION TAB is given here')]),
  ],
  'nlfgen_unknown_table': [
    (2, 27, 'error', "no FUNCTION card gives the table 'T'",
     []),
  ],
  'storage_no_size': [
    (2, 9, 'error', 'STORAGE A: give the number of elements as a positive integer '
                    'constant of at most 100000, as in A(10)',
     []),
  ],
  'storage_size_zero': [
    (2, 9, 'error', 'STORAGE A: give the number of elements as a positive integer '
                    'constant of at most 100000, as in A(10)',
     []),
  ],
  'storage_size_real': [
    (2, 9, 'error', 'STORAGE A: give the number of elements as a positive integer '
                    'constant of at most 100000, as in A(10)',
     []),
  ],
  'storage_twice': [
    (2, 15, 'error', "array 'A' is declared twice",
     [(2, 9, 'first declared here')]),
  ],
  'storage_size_huge': [
    (2, 9, 'error', 'STORAGE A: give the number of elements as a positive integer '
                    'constant of at most 100000, as in A(10)',
     []),
  ],
  'storage_two_dimensions': [
    (2, 9, 'error', 'STORAGE A: give the number of elements as a positive integer '
                    'constant of at most 100000, as in A(10)',
     []),
  ],
  'storage_scalar_use': [
    (4, 21, 'error', "'A' is an array: name one element, as in A(1)",
     []),
  ],
  'table_undeclared_array': [
    (2, 7, 'error', "'B' is not an array: no STORAGE card declares it",
     []),
  ],
  'fixed_element': [
    (3, 7, 'error', 'FIXED declares names, not elements: write FIXED N to make every '
                    "element of the array 'N' INTEGER",
     []),
  ],
  'fixed_empty': [
    (2, 6, 'error', 'expected name',
     []),
  ],
  'fixed_after_model': [
    (5, 1, 'error', 'only data and control cards may follow END: a rerun cannot change '
                    'the model',
     [(4, 1, 'the first END is here')]),
  ],
  'fixed_system_name': [
    (2, 7, 'error', "'TIME' is a system variable and cannot be FIXED",
     []),
  ],
  'fixed_number': [
    (2, 7, 'error', 'expected name',
     []),
  ],
  'intgrl_four_arguments': [
    (2, 8, 'error', "'INTGRL' takes 2 arguments (IC, RATE), or 3 for an array integrator "
                    '(IC, RATE, N), not 4',
     []),
  ],
  'intgrl_two_outputs': [
    (2, 11, 'error', "'INTGRL' has 1 output, not 2",
     []),
  ],
  'intgrl_in_terminal': [
    (4, 8, 'error', 'INTGRL is allowed only in DYNAMIC, not in TERMINAL',
     []),
  ],
  'intgrl_array_size_variable': [
    (3, 25, 'error', 'the third argument of INTGRL, the number of elements, must be a '
                    'positive integer constant',
     []),
  ],
  'intgrl_state_twice': [
    (3, 4, 'error', "'Y' is computed twice in DYNAMIC",
     [(2, 4, 'first computed here')]),
  ],
  'realpl_missing_argument': [
    (2, 8, 'error', "'REALPL' takes 3 arguments, not 2",
     []),
  ],
  'realpl_in_expression': [
    (2, 14, 'error', 'REALPL must be the whole right-hand side of its statement, as in Y = '
                    'REALPL(IC, P, X)',
     []),
  ],
  'ledlag_in_expression': [
    (2, 12, 'error', 'LEDLAG must be the whole right-hand side of its statement, as in Y = '
                    'LEDLAG(P1, P2, X)',
     []),
  ],
  'cmpxpl_four_arguments': [
    (2, 8, 'error', "'CMPXPL' takes 5 arguments, not 4",
     []),
  ],
  'modint_three_arguments': [
    (2, 8, 'error', "'MODINT' takes 4 arguments, not 3",
     []),
  ],
  'step_no_argument': [
    (2, 20, 'error', "'STEP' takes 1 argument, not 0",
     []),
  ],
  'ramp_two_arguments': [
    (2, 20, 'error', "'RAMP' takes 1 argument, not 2",
     []),
  ],
  'sine_two_arguments': [
    (2, 20, 'error', "'SINE' takes 3 arguments, not 2",
     []),
  ],
  'limit_two_arguments': [
    (2, 20, 'error', "'LIMIT' takes 3 arguments, not 2",
     []),
  ],
  'fcnsw_three_arguments': [
    (2, 20, 'error', "'FCNSW' takes 4 arguments, not 3",
     []),
  ],
  'insw_four_arguments': [
    (2, 20, 'error', "'INSW' takes 3 arguments, not 4",
     []),
  ],
  'outsw_one_output': [
    (2, 8, 'error', "'OUTSW' has two outputs: write it as the whole statement Y1, Y2 = "
                    'OUTSW(...)',
     []),
  ],
  'outsw_in_expression': [
    (2, 14, 'error', "'OUTSW' has two outputs: write it as the whole statement Y1, Y2 = "
                    'OUTSW(...)',
     []),
  ],
  'amax1_one_argument': [
    (2, 20, 'error', "'AMAX1' takes at least 2 arguments, not 1",
     []),
  ],
  'not_two_arguments': [
    (2, 20, 'error', "'NOT' takes 1 argument, not 2",
     []),
  ],
  'and_misspelt': [
    (2, 20, 'error', "unknown function 'ADN'",
     [(2, 20, "did you mean 'AND'?")]),
  ],
  'delay_three_needed': [
    (2, 8, 'error', "'DELAY' takes 3 arguments, not 2",
     []),
  ],
  'deriv_one_argument': [
    (2, 8, 'error', "'DERIV' takes 2 arguments, not 1",
     []),
  ],
  'zhold_one_argument': [
    (2, 8, 'error', "'ZHOLD' takes 2 arguments, not 1",
     []),
  ],
  'gauss_two_arguments': [
    (2, 8, 'error', "'GAUSS' takes 3 arguments, not 2",
     []),
  ],
  'rndgen_no_argument': [
    (2, 8, 'error', "'RNDGEN' takes 1 argument, not 0",
     []),
  ],
  'pulse_one_argument': [
    (2, 8, 'error', "'PULSE' takes 2 arguments, not 1",
     []),
  ],
  'impuls_one_argument': [
    (2, 8, 'error', "'IMPULS' takes 2 arguments, not 1",
     []),
  ],
  'hstrss_three_arguments': [
    (2, 8, 'error', "'HSTRSS' takes 4 arguments, not 3",
     []),
  ],
  'rst_two_arguments': [
    (2, 8, 'error', "'RST' takes 3 arguments, not 2",
     []),
  ],
  'impl_two_arguments': [
    (2, 8, 'error', "'IMPL' takes 3 arguments, not 2",
     []),
  ],
  'impl_in_terminal': [
    (4, 8, 'error', 'IMPL is allowed only in INITIAL and DYNAMIC, not in TERMINAL',
     []),
  ],
  'impl_in_expression': [
    (2, 14, 'error', 'IMPL must be the whole right-hand side of its statement, as in Y = '
                    'IMPL(1.0, 1.0E-6, F)',
     []),
  ],
  'mod_real_misspelt': [
    (2, 20, 'error', "unknown function 'AMODD'",
     [(2, 20, "did you mean 'AMOD'?")]),
  ],
  'finish_no_value': [
    (4, 10, 'error', 'expected expression',
     []),
  ],
  'finish_empty': [
    (4, 7, 'error', 'expected name',
     []),
  ],
  'finish_not_equal': [
    (4, 8, 'error', 'FINISH X .NE. value cannot end a run where X reaches a value: use '
                    'X=value, or .GT., .GE., .LT., .LE.',
     []),
  ],
  'finish_bad_relation': [
    (4, 10, 'error', "unknown operator '.GZ.'",
     [(4, 10, "did you mean '.GT.'?")]),
  ],
  'finish_unknown_right': [
    (5, 10, 'error', "FINISH names unknown variable 'ZZ'",
     [(5, 10, "did you mean 'Z'?")]),
  ],
  'finish_overflow': [
    (4, 10, 'error', 'number out of range: 1.0E400 is larger than the largest double, '
                    'about 1.8E308',
     []),
  ],
  'reset_timer': [
    (5, 7, 'error', 'not supported yet: RESET TIMER',
     []),
  ],
  'reset_empty': [
    (5, 6, 'error', 'expected name',
     []),
  ],
  'end_with_text': [
    (4, 5, 'error', 'expected end of statement',
     []),
  ],
  'stop_with_text': [
    (5, 6, 'error', 'expected end of statement',
     []),
  ],
  'rename_no_new_name': [
    (2, 13, 'error', 'expected name',
     []),
  ],
  'rename_empty': [
    (2, 7, 'error', 'expected name',
     []),
  ],
  'rename_to_number': [
    (2, 13, 'error', 'expected name',
     []),
  ],
  'after_stop_not_fortran': [
    (6, 1, 'error', "columns 1-5 of a FORTRAN card hold the statement number; found 'T'",
     [(6, 7, 'FORTRAN statements start in column 7')]),
  ],
  'fortran_main_program': [
    (6, 7, 'error', 'statement outside a FUNCTION or SUBROUTINE (a main program is not '
                    'supported)',
     []),
  ],
  'fortran_no_end': [
    (6, 7, 'error', 'RATE has no END statement',
     []),
  ],
  'fortran_unknown_subroutine': [
    (4, 12, 'error', "CALL of 'SHIFT': no SUBROUTINE of that name follows STOP",
     []),
  ],
  'fortran_function_called_as_subroutine': [
    (4, 12, 'error', "'RATE' is a FUNCTION: use it in an expression, not in CALL",
     [(9, 7, "'RATE' is defined here")]),
  ],
  'fortran_subroutine_as_function': [
    (2, 20, 'error', "'SHIFT' is a SUBROUTINE: it cannot be used in an expression (CALL it "
                    'from a NOSORT section)',
     []),
  ],
  'fortran_defined_twice': [
    (10, 7, 'error', 'subprogram RATE is defined twice',
     []),
  ],
  'fortran_syntax': [
    (7, 18, 'error', 'expected expression',
     []),
  ],
  'fortran_unknown_statement': [
    (7, 7, 'error', 'FORTRAN statement READ is not supported',
     []),
  ],
  'fortran_do_unclosed': [
    (8, 10, 'error', 'DO 10: statement 10 does not follow it in RATE',
     []),
  ],
  'fortran_array_bounds_runtime': [
    (4, 1, 'error', "run 1: simulation failed at TIME = 0: in RATE: array subscript out of bounds: subscript 1 of A is 4, the bounds are 1:3",
     [(9, 7, 'the subprogram fails here'),
      (2, 4, "rate of 'Y' is computed here")]),
  ],
  'fortran_sqrt_negative_runtime': [
    (4, 1, 'error', "run 1: simulation failed at TIME = 0: in RATE: SQRT of a negative argument",
     [(7, 14, 'the subprogram fails here'),
      (2, 4, "rate of 'Y' is computed here")]),
  ],
  'fortran_division_by_zero_runtime': [
    (4, 1, 'error', "run 1: simulation failed at TIME = 0: in RATE: INTEGER division by zero",
     [(8, 12, 'the subprogram fails here'),
      (2, 4, "rate of 'Y' is computed here")]),
  ],
  'fortran_recursive': [
    (7, 23, 'error', 'FUNCTION RATE refers to itself (FORTRAN IV has no recursion)',
     []),
  ],
  'fortran_common_after_stop': [
    (7, 7, 'warning', 'COMMON without names declares nothing',
     []),
  ],
  'write_no_format': [
    (4, 13, 'error', 'expected WRITE(6, n): the unit 6 and the number of a FORMAT statement',
     []),
  ],
  'write_in_sorted': [
    (3, 7, 'error', 'FORTRAN statements, statement numbers, CONTINUE and CALL are allowed '
                    'only in NOSORT sections, PROCEDUREs and TERMINAL',
     []),
    (4, 4, 'error', 'FORTRAN statements, statement numbers, CONTINUE and CALL are allowed '
                    'only in NOSORT sections, PROCEDUREs and TERMINAL',
     []),
  ],
  'format_unclosed': [
    (5, 22, 'error', "FORMAT list is not closed with ')'",
     []),
  ],
  'format_width_missing': [
    (5, 18, 'error', 'the edit descriptor needs a field width',
     []),
  ],
  'format_hollerith_short': [
    (5, 20, 'error', 'the Hollerith text runs past the end of the statement',
     []),
  ],
  'format_quote_unclosed': [
    (5, 30, 'error', 'quoted text is not closed',
     []),
  ],
  'write_label_is_not_format': [
    (4, 15, 'error', 'statement 10 is not a FORMAT statement',
     [(5, 4, 'statement 10 is here')]),
  ],
  'debug_no_arguments': [
    (3, 4, 'error', 'CALL DEBUG takes 2 arguments (N, T), not 0',
     []),
  ],
  'debug_one_argument': [
    (3, 4, 'error', 'CALL DEBUG takes 2 arguments (N, T), not 1',
     []),
  ],
  'debug_in_terminal': [
    (4, 4, 'error', 'CALL DEBUG belongs in DYNAMIC, not TERMINAL: it dumps the variables '
                    'at the integration steps',
     []),
  ],
  'debug_negative_count': [
    (3, 15, 'error', 'CALL DEBUG(N, T): N, the number of dumps, must be a whole number '
                    'from 1 to 1000000',
     []),
  ],
  'debug_real_count': [
    (3, 15, 'error', 'CALL DEBUG(N, T): N, the number of dumps, must be a whole number '
                    'from 1 to 1000000',
     []),
  ],
  'data_enddata_skipped': [
    (3, 1, 'error', 'DATA ... ENDDATA is not supported: the manual text available names '
                    'these S/360 CSMP cards but not what the cards between them hold',
     []),
  ],
  'data_without_enddata': [
    (3, 1, 'error', 'DATA ... ENDDATA is not supported: the manual text available names '
                    'these S/360 CSMP cards but not what the cards between them hold',
     []),
  ],
  'enddata_alone': [
    (3, 1, 'error', 'ENDDATA without DATA',
     []),
  ],
  'runtime_division_by_zero': [
    (6, 1, 'error', "run 1: simulation failed at TIME = 0.5: rate of 'Y' is -Inf",
     [(3, 4, "rate of 'Y' becomes -Inf here")]),
  ],
  'runtime_log_of_negative': [
    (6, 1, 'error', "run 1: simulation failed at TIME = 0.5: rate of 'Y' is NaN",
     [(3, 4, "rate of 'Y' becomes NaN here")]),
  ],
  'runtime_overflow': [
    (5, 1, 'error', 'run 1: simulation failed at TIME = 1: step size below DELMIN '
                    '(2e-07): the error bounds ABSERR + RELERR*|Y| cannot be met',
     []),
  ],
  'runtime_delmin': [
    (5, 1, 'error', 'run 1: simulation failed at TIME = 0.999999: step size below DELMIN '
                    '(1e-06): the error bounds ABSERR + RELERR*|Y| cannot be met',
     []),
  ],
  'runtime_nosort_loop': [
    (8, 1, 'error', 'run 1: simulation failed at TIME = 0: the NOSORT section stopped: '
                    'more than 1000000 jumps back in one pass (a loop that never ends?)',
     [(3, 1, 'the block begins here')]),
  ],
  'runtime_second_run_fails': [
    (6, 1, 'error', "run 2: simulation failed at TIME = 0: rate of 'Y' is -Inf",
     [(3, 4, "rate of 'Y' becomes -Inf here")]),
  ],
  'expr_unbalanced_close': [
    (2, 23, 'error', 'expected end of statement',
     []),
  ],
  'expr_two_operators': [
    (2, 24, 'error', 'expected expression',
     []),
  ],
  'expr_missing_left_side': [
    (2, 4, 'error', 'expected statement',
     []),
  ],
  'expr_self_reference': [
    (2, 4, 'error', 'algebraic loop in DYNAMIC: X',
     [(2, 4, "'X' (line 2) needs 'X'")]),
  ],
  'expr_unknown_in_initial': [
    (3, 13, 'error', "undefined variable 'Q0'",
     [(3, 13, "did you mean 'Y0'?")]),
  ],
  'expr_exponent_overflow_double': [
    (2, 21, 'error', 'number out of range: 2.0D+309 is larger than the largest double, '
                    'about 1.8E308',
     []),
  ],
  'card_past_column_80': [
    (2, 81, 'warning', 'text beyond column 80 is ignored (CSMP reads columns 1-72)',
     []),
  ],
  'card_tab_expansion': [
    (2, 26, 'error', "undefined variable 'Q'",
     [(2, 26, "did you mean 'Y'?")]),
  ],
  'card_lowercase': [
    (2, 21, 'error', "undefined variable 'K'",
     [(2, 21, "did you mean 'Y'?")]),
  ],
  'card_control_char': [
    (2, 21, 'error', 'invalid byte 0x07 in card: CSMP decks are ASCII text',
     []),
  ],
  'terminal_reads_unset': [
    (4, 12, 'error', "undefined variable 'QQ'",
     []),
  ],
  'dynamic_twice': [
    (4, 1, 'error', 'statement out of sequence: DYNAMIC cannot follow DYNAMIC',
     [(2, 1, 'DYNAMIC begins here')]),
  ],
  'terminal_twice': [
    (5, 1, 'error', 'statement out of sequence: TERMINAL cannot follow TERMINAL',
     [(3, 1, 'TERMINAL begins here')]),
  ],
  'sequence_field_digits': [
    (2, 21, 'error', "undefined variable 'Q'",
     [(2, 21, "did you mean 'Y'?")]),
  ],
  'comment_utf8_error_after': [
    (3, 19, 'error', 'TIMER PRDEL must be positive',
     []),
  ],
  'label_utf8': [
    (6, 10, 'error', "PRINT names unknown variable 'YY'",
     [(6, 10, "did you mean 'Y'?")]),
  ],
  'continuation_long': [
    (4, 20, 'error', "undefined variable 'Q'",
     [(4, 20, "did you mean 'Z'?")]),
  ],
  'nosort_do_real_variable': [
    (5, 13, 'error', "the DO variable 'K' must be FIXED (INTEGER)",
     []),
  ],
  'nosort_label_on_sorted': [
    (3, 4, 'error', 'FORTRAN statements, statement numbers, CONTINUE and CALL are allowed '
                    'only in NOSORT sections, PROCEDUREs and TERMINAL',
     []),
  ],
  'nosort_call_unknown_in_terminal': [
    (4, 12, 'error', "CALL of 'REPORT': no SUBROUTINE of that name follows STOP",
     []),
  ],
  'fortran_implicit': [
    (7, 7, 'error', 'FORTRAN statement IMPLICIT is not supported',
     []),
  ],
  'fortran_goto_undefined': [
    (7, 13, 'error', 'statement number 99 is not defined in RATE',
     []),
  ],
  'crlf_line_ends': [
    (2, 21, 'error', "undefined variable 'Q'",
     [(2, 21, "did you mean 'Y'?")]),
  ],
  'fortran_subroutine_arity': [
    (4, 12, 'error', "SUBROUTINE 'SHIFT' takes 2 arguments, not 3",
     [(9, 7, "'SHIFT' is defined here")]),
  ],
  'fortran_log_runtime': [
    (4, 1, 'error', "run 1: simulation failed at TIME = 0: in RATE: logarithm of an argument <= 0",
     [(7, 14, 'the subprogram fails here'),
      (2, 4, "rate of 'Y' is computed here")]),
  ],
  'runtime_fixed_step_blowup': [
    (6, 1, 'error', "run 1: simulation failed at TIME = 0.1: rate of 'Y' is +Inf",
     [(3, 4, "rate of 'Y' becomes +Inf here")]),
  ],
  'runtime_afgen_nan': [
    (7, 1, 'error', "run 1: simulation failed at TIME = 0.5: 'X' is NaN",
     [(3, 4, "'X' becomes NaN here")]),
  ],
  'runtime_subscript_variable': [
    (12, 1, 'error', "run 1: simulation failed at TIME = 0.75: subscript 4 of 'A' is "
                    'outside its bounds, 1 to 3',
     [(7, 7, "in 'Z'")]),
  ],
  'param_list_continued': [
    (3, 4, 'error', 'expected number',
     []),
  ],
  'timer_delmax_below_default_delmin': [
    (3, 19, 'error', 'TIMER DELMIN 1e-07 (its default, FINTIM*1E-7) is larger than DELMAX '
                    '1e-300: the solver needs DELMIN <= DELMAX',
     []),
  ],
  'table_element_computed': [
    (5, 7, 'warning', "'A(2)' is given on TABLE at line 3 and computed here at line 5; the "
                    'computed value is used',
     [(3, 7, "'A(2)' is given here")]),
  ],
  'procedure_output_computed_outside': [
    (6, 4, 'error', "'Z' is computed twice in DYNAMIC",
     [(4, 4, 'first computed here')]),
  ],
  'macro_used_undefined': [
    (2, 9, 'error', "unknown function 'LAG'",
     []),
  ],
  'incon_list_two_cards': [
    (3, 7, 'error', "only one multi-valued data item is allowed per END block; 'K' has a "
                    'list too',
     [(2, 7, "the list of 'K' is here")]),
  ],
  'continue_param_list': [
    (6, 7, 'warning', "a continued run takes one value: only the last value of 'K', 3, is used",
     []),
  ],
  'continue_fintim_not_larger': [
    (5, 1, 'error', 'run 2 continues run 1, which ends at its FINTIM 1, but its FINTIM is '
                    '1: FINTIM counts from TIME 0, so give a larger one on a TIMER card '
                    'before CONTINUE',
     []),
  ],
  'expr_nested_too_deeply': [
    (2, 4, 'error', 'statement nested too deeply (more than 100 levels of parentheses, '
                    "'**' and '.NOT.')",
     []),
  ],
  'literal_underflow': [
    (2, 21, 'warning', 'number 1.0E-400 is smaller than the smallest double, about 4.9E-324, '
                    'and reads as 0',
     []),
  ],
  'output_element_bounds': [
    (6, 13, 'error', "subscript 0 is outside the bounds of 'A', 1 to 3",
     [(2, 9, "'A' is declared here")]),
  ],
  'prepare_element_bounds': [
    (6, 14, 'error', "subscript 9 is outside the bounds of 'A', 1 to 3",
     [(2, 9, "'A' is declared here")]),
  ],
  'subscript_not_integer': [
    (4, 23, 'error', "the subscript of 'A' must be INTEGER: an integer constant, a FIXED "
                    'name or an expression of them',
     []),
  ],
})
EXIT.update({
    'structure_card_after_endjob': 0, 'param_computed_name': 0, 'param_integrator_output': 0,
    'param_in_initial_assigned': 0, 'timer_unknown_name': 0, 'timer_too_many_points': 65,
    'timer_too_many_steps': 65, 'page_width_out_of_range': 0, 'fortran_array_bounds_runtime': 1,
    'fortran_sqrt_negative_runtime': 1, 'fortran_division_by_zero_runtime': 1,
    'fortran_common_after_stop': 0, 'runtime_division_by_zero': 1, 'runtime_log_of_negative': 1,
    'runtime_overflow': 1, 'runtime_delmin': 1, 'runtime_nosort_loop': 1,
    'runtime_second_run_fails': 1, 'card_past_column_80': 0, 'fortran_log_runtime': 1,
    'runtime_fixed_step_blowup': 1, 'runtime_afgen_nan': 1, 'runtime_subscript_variable': 1,
    'table_element_computed': 0, 'continue_param_list': 0, 'continue_fintim_not_larger': 65,
    'literal_underflow': 0,
})
E.update({
  'defining_card_bad_byte': [(3, 24, 'error', 'invalid byte 0xC3 in card: CSMP decks are ASCII text', [])],
  'defining_card_syntax': [(3, 30, 'error', "expected ',' or ')'", []),
                           (4, 18, 'error', "expected ',' or ')'", []),
                           (5, 32, 'error', "expected ')'", [])],
  'tolerances_both_zero': [(4, 8, 'error', "RELERR and ABSERR of 'Y' are both zero: its error bound "
                            "ABSERR + RELERR*|Y| is zero, which no step can meet; give one of them a "
                            "positive value", [])],
})
E.update({
  'runtime_initial_sqrt': [(7, 1, 'error', "run 1: INITIAL failed: 'Y0' is NaN",
                            [(3, 4, "'Y0' becomes NaN here")])],
  'runtime_terminal_division': [(7, 1, 'error', "run 1: TERMINAL failed: 'Z' is +Inf",
                                 [(4, 4, "'Z' becomes +Inf here")])],
})
EXIT.update({'runtime_initial_sqrt': 1, 'runtime_terminal_division': 1})
E.update({
  'param_duplicate': [(2, 14, 'warning', "'K' is given twice before the same END: this value "
                       "replaces the first", [(2, 7, 'first given here')])],
  'timer_duplicate': [(3, 19, 'warning', "'FINTIM' is given twice before the same END: this value "
                       "replaces the first", [(3, 7, 'first given here')])],
})
EXIT.update({'param_duplicate': 0, 'timer_duplicate': 0})
E.update({
  'storage_after_end': [(5, 1, 'error', 'only data and control cards may follow END: a rerun '
                         'cannot change the model', [(4, 1, 'the first END is here')])],
  'relerr_fixed_method': [(5, 8, 'warning', 'RELERR and ABSERR have no effect under METHOD RECT: '
                           'a fixed-step method takes steps of DELT', [])],
  'delay_negative_time': [(2, 18, 'error', 'the delay P of DELAY(N, P, X) must not be negative, '
                           'not -0.5: X(TIME - P) would lie in the future', [])],
})
EXIT.update({'relerr_fixed_method': 0})
E.update({
  'fixed_integrator': [(2, 7, 'error', "'Y' is an integrator output and cannot be FIXED: an "
                        'integral is REAL', [(3, 4, 'the integrator is here')])],
  'initial_computes_state': [(3, 4, 'error', "'Y' is an integrator output: INITIAL cannot give it "
                              'a value; its initial condition is the first argument of its '
                              'integrator', [(5, 4, 'the integrator is here')])],
})
E.update({
  'function_variable_name': [(2, 1, 'error', "'Y' names both a FUNCTION table and a variable: "
                              'give one of them another name', [(3, 4, 'the variable is here')])],
  'incon_in_model_name': [(2, 1, 'error', "'TAB' names both a FUNCTION table and a variable: "
                           'give one of them another name', [(3, 7, 'the variable is here')])],
})
# -- end of catalogue --
# -- diagnostics: hangs, cascades, wrong or vague messages --
E.update({
  'fortran_infinite_loop': [
    (4, 1, 'error', "run 1: simulation failed at TIME = 0: in RATE: stopped: more than 1000000 jumps back in one call (a loop that never ends?)",
     [(8, 7, 'the subprogram fails here'),
      (2, 4, "rate of 'Y' is computed here")]),
  ],
  'timer_stiff_delmax_tiny': [
    (4, 19, 'error', 'FINTIM 1 with DELMAX 1e-300 asks for more than 1000000000 steps (1e+300)',
     []),
  ],
  'param_repeat_huge': [
    (1, 10, 'error', "the list of 'K' has more than 100000 values (one run each): 1000000000*1 "
                     'repeats its value 1000000000 times',
     []),
  ],
  'macro_exponential_expansion': [
    (64, 4, 'error', "the macro expansions reach more than 100000 statements here, expanding "
                     "MACRO 'M20' (each use of a macro copies its body, so macros that use "
                     'others several times multiply)',
     []),
  ],
  'timer_fintim_tiny': [
    (3, 7, 'error', 'FINTIM 1e-300 is too small for the solver: FINTIM times the step limit '
                    '1e-302 is below 1e-300, where its arithmetic on times underflows; give the '
                    'model a larger unit of time',
     []),
  ],
  'param_no_equals': [(2, 8, 'error', "expected '=' after 'K'", [])],
  'param_element': [
    (3, 7, 'error', "PARAM cannot give array elements: give the values of 'A' on a TABLE card, "
                    'as in TABLE A(1)=1.0',
     []),
  ],
  'table_too_many_values': [
    (3, 7, 'error', "TABLE gives 4 values for the 3 elements of 'A' named here", []),
  ],
  'table_too_few_values': [
    (3, 7, 'error', "TABLE gives 2 values for the 3 elements of 'A' named here", []),
  ],
  'table_out_of_bounds': [
    (3, 9, 'error', "TABLE gives 3 values from A(2); 'A' has 3 elements, 2 from there on",
     [(2, 9, "'A' is declared here")]),
  ],
  'table_range_reversed': [(3, 9, 'error', "the range 3-1 of 'A' is empty", [])],
  'table_no_subscript': [(3, 8, 'error', 'expected subscripts', [])],
  'table_subscript_zero': [
    (3, 9, 'error', "subscript 0 is outside the bounds of 'A', 1 to 3",
     [(2, 9, "'A' is declared here")]),
  ],
  'rename_to_table': [
    (2, 13, 'error', "'TAB' is a FUNCTION table in this deck; RENAME needs a name the deck does "
                     'not use otherwise',
     [(3, 10, 'declared here')]),
  ],
  'table_repeat_past_end': [
    (2, 9, 'error', "TABLE gives 1000000000 values from A(1); 'A' has 3 elements",
     [(1, 9, "'A' is declared here")]),
  ],
  'procedure_nested': [
    (4, 1, 'error', 'a PROCEDURE cannot stand inside a PROCEDURE',
     [(3, 1, 'the open block begins here')]),
  ],
  'procedure_in_nosort': [
    (4, 1, 'error', 'a PROCEDURE cannot stand inside a NOSORT section, which is procedural '
                    'already',
     [(3, 1, 'the open block begins here')]),
  ],
  'procedure_no_outputs': [
    (3, 1, 'error', 'PROCEDURE needs its outputs and inputs, as in PROCEDURE Z = CLIP(Y)', []),
  ],
  'macro_nested_definition': [
    (3, 1, 'error', 'a MACRO definition cannot hold another one',
     [(2, 9, "MACRO 'OUTER' is not closed by ENDMAC before it")]),
  ],
  'macro_no_label': [(2, 1, 'error', 'MACRO needs its label, as in MACRO Y = NAME(X)', [])],
  'macro_endmac_text': [(4, 8, 'error', 'expected end of statement', [])],
  'segment_card_with_text': [(2, 9, 'error', 'expected end of statement', [])],
  'page_xyplot_unknown': [
    (6, 17, 'error', "PAGE XYPLOT names unknown variable 'ZZ'", [(6, 17, "did you mean 'Z'?")]),
  ],
  'format_no_label': [
    (5, 7, 'error', 'a FORMAT statement needs a statement number (10 FORMAT(...))', []),
  ],
  'timer_prdel_not_divisor': [
    (3, 19, 'warning', 'run 1: PRDEL 0.3 is not a whole fraction of FINTIM 1; using '
                       '0.3333333333333333',
     []),
  ],
  'timer_prdel_above_fintim': [
    (3, 19, 'warning', 'run 1: PRDEL 2 is not a whole fraction of FINTIM 1; using 1', []),
  ],
  'timer_delt_above_prdel': [
    (4, 30, 'warning', 'run 1: DELT 0.3 is not a submultiple of PRDEL 0.5; using 0.25', []),
  ],
  'reset_unknown': [
    (6, 7, 'error', "unknown RESET list 'PRITN'; RESET takes PRINT, FINISH, PREPARE, PRTPLT, "
                    'OUTPUT, PAGE, RANGE or LABEL',
     [(6, 7, "did you mean 'PRINT'?")]),
  ],
  'print_table_name': [
    (5, 10, 'error', "'TAB' is a FUNCTION table, not a variable: read it through AFGEN or "
                     'NLFGEN, as in AFGEN(TAB, X)',
     [(2, 1, 'FUNCTION TAB is given here')]),
  ],
  'finish_table_name': [
    (5, 8, 'error', "'TAB' is a FUNCTION table, not a variable: read it through AFGEN or "
                    'NLFGEN, as in AFGEN(TAB, X)',
     [(2, 1, 'FUNCTION TAB is given here')]),
  ],
  'afgen_variable_as_table': [
    (3, 26, 'error', "'X' is a variable, not a FUNCTION table: the first argument of AFGEN "
                     'names a table a FUNCTION card gives',
     []),
  ],
  'builtin_as_variable': [
    (2, 20, 'error', "'SQRT' is a built-in function, not a variable: call it as in SQRT(X)", []),
  ],
  'subscript_on_scalar': [
    (3, 8, 'error', "'Y' is not an array: no STORAGE card declares it", []),
  ],
  'expr_number_on_left': [
    (2, 4, 'error', "the left side of '=' must be the name of a variable, not a number", []),
  ],
  'print_number': [(4, 10, 'error', 'expected name', [])],
  'function_name_value': [(2, 27, 'error', 'expected number', [])],
  'param_trailing_comma': [(2, 13, 'error', "expected NAME=value after ','", [])],
  'constant_bad_number': [
    (2, 12, 'error', "malformed number '1.0E+': digits expected after the exponent", []),
  ],
  'incon_two_decimal_points': [
    (2, 10, 'error', "malformed number '1.0.5': a number has one decimal point", []),
  ],
  'param_repeat_not_integer': [
    (2, 15, 'error', 'a repeat count n*v is a whole number, not 2.5', []),
  ],
  'param_repeat_overflow': [
    (1, 10, 'error', 'the repeat count 99999999999999999999 is too large', []),
  ],
  'param_expression': [(2, 12, 'error', 'PARAM takes a number, not an expression', [])],
  'timer_fintim_nan_expression': [
    (3, 17, 'error', 'TIMER takes a number, not an expression', []),
  ],
  'print_expression': [(4, 8, 'error', 'PRINT takes names, not expressions', [])],
  'subscript_missing': [(3, 6, 'error', 'expected subscript', []),
                        (4, 9, 'error', 'expected subscript', [])],
  'expr_known_operator_first': [(2, 8, 'error', 'expected expression', []),
                                (3, 14, 'error', 'expected expression', [])],
  'several_targets_one_value': [(2, 4, 'error', 'several targets need a block with several outputs, '
                                'as in Y1, Y2 = OUTSW(X1, X2) or a MACRO with several outputs: '
                                'this right-hand side has one value', [])],
  'expr_bad_dot_operator': [
    (3, 10, 'error', "unknown operator '.GRT.'", [(3, 10, "did you mean '.GT.'?")]),
  ],
  'expr_empty_argument': [(2, 30, 'error', 'expected expression', [])],
  'expr_string': [(2, 21, 'error', 'a quoted string is not a value', [])],
  'expr_unknown_function_misspelt_user': [
    (2, 20, 'error', "unknown function 'RAET'", [(2, 20, "did you mean 'RATE'?")]),
  ],
  'method_empty': [
    (3, 7, 'error', 'METHOD needs the name of a method: RKS, RKSDP, MILNE, STIFF, RKSFX, RECT, '
                    'TRAPZ, SIMP or ADAMS',
     []),
  ],
  'method_number': [
    (3, 8, 'error', 'METHOD needs the name of a method: RKS, RKSDP, MILNE, STIFF, RKSFX, RECT, '
                    'TRAPZ, SIMP or ADAMS',
     []),
  ],
  'finish_list': [(4, 14, 'error', 'FINISH takes one value for each variable', [])],
  'finish_element_bounds': [
    (11, 9, 'error', 'FINISH names a variable, not an array element', []),
  ],
  'storage_param_same_name': [
    (3, 7, 'error', "'A' is a STORAGE array: give its values on a TABLE card, as in TABLE "
                    'A(1)=1.0',
     []),
  ],
  'relerr_whole_array_not_state': [
    (6, 8, 'error', "RELERR names 'A', which is not an integrator output", []),
  ],
  'rename_new_name_used_old': [
    (3, 21, 'error', "undefined variable 'TIME'", [(2, 8, "RENAME calls TIME 'T' here")]),
  ],
  'rename_prints_old': [
    (5, 10, 'error', "PRINT names unknown variable 'FINTIM'",
     [(2, 8, "RENAME calls FINTIM 'FIN' here")]),
  ],
  'card_continuation_at_end': [
    (2, 24, 'error', "the statement is continued ('...') onto the TIMER card after it", []),
  ],
  'write_unclosed_list': [
    (4, 18, 'error', "expected ')' after the FORMAT statement number", []),
  ],
})
EXIT.update({
    'fortran_infinite_loop': 1, 'timer_prdel_not_divisor': 0, 'timer_prdel_above_fintim': 0,
    'timer_delt_above_prdel': 0,
})
# -- the cause of a failure, and cards that would otherwise say nothing --
E.update({
  'function_no_name': [
    (2, 10, 'error', "expected the table's name between FUNCTION and '='", []),
  ],
  # I = 0, so J = 1/I divides an INTEGER by zero: no infinity, the division is the cause.
  'runtime_integer_division_zero': [
    (7, 1, 'error', 'run 1: simulation failed at TIME = 0: INTEGER division by zero (1/0)',
     [(4, 4, "in 'J'")]),
  ],
  # X*X + 1 = X has no real root once the STEP is 1, from TIME 0.5 on.
  'runtime_impl_dynamic_fails': [
    (7, 1, 'error', "run 1: simulation failed at TIME = 0.5: the implicit loop of 'X' (IMPL at "
                    'line 2: X, F) did not converge to the error bound 1e-06 in 100 iterations',
     [(2, 4, "in implicit loop of 'X'")]),
  ],
})
EXIT.update({'runtime_integer_division_zero': 1, 'runtime_impl_dynamic_fails': 1})
E.update({
  # FINTIM = 1E300 with the defaults: the steps grow until an update overflows; the state
  # that lost its value is named.
  'timer_fintim_huge': [
    (4, 1, 'error', "run 1: simulation failed at TIME = 3e+292: state 'Y' is +Inf",
     [(2, 4, "'Y' is integrated here")]),
  ],
})
EXIT.update({'timer_fintim_huge': 1})
E.update({
  # TAB covers TIME 0 to 0.5 and the run goes on to 1: said once, at the call.
  'afgen_out_of_range': [
    (3, 20, 'warning', 'run 1: input 0.54836 to FUNCTION TAB is above its range [0, 0.5] at '
                       'TIME = 0.54836; the last value is used',
     [(2, 1, 'the table is given here')]),
  ],
})
EXIT.update({'afgen_out_of_range': 0})
E.update({
  'procedure_output_not_computed': [
    (3, 14, 'error', "output 'W' of PROCEDURE 'CLIP' is not computed in its body", []),
  ],
})
E.update({
  'fortran_builtin_name': [
    (6, 7, 'error', "a FUNCTION cannot be named 'SQRT', the name of a built-in function: the "
                    "model's calls of SQRT would not reach it",
     []),
  ],
  'fortran_function_no_result': [
    (6, 7, 'error', 'FUNCTION RATE never assigns a value to RATE, which is what it returns', []),
  ],
})
E.update({
  'format_i_for_real': [
    (4, 19, 'error', "FORMAT 10 edits 'Y', a REAL, with an I descriptor: it is for INTEGER "
                     '(FIXED) values; use F or E',
     []),
  ],
  'fortran_write_edit_type': [
    (6, 1, 'error', 'run 1: TERMINAL failed: in SHOW: FORMAT 10 edits value 1 of this WRITE, a '
                    'REAL, with an I descriptor (it is for INTEGER values; use F or E)',
     [(9, 7, 'the subprogram fails here'), (4, 7, 'in the block that begins here')]),
  ],
  'fortran_call_fails_in_terminal': [
    (6, 1, 'error', 'run 1: TERMINAL failed: in SHOW: SQRT of a negative argument',
     [(9, 11, 'the subprogram fails here'), (4, 7, 'in the block that begins here')]),
  ],
})
EXIT.update({'fortran_write_edit_type': 1, 'fortran_call_fails_in_terminal': 1})
E.update({
  'nosort_computed_goto_real': [
    (5, 23, 'error', 'the index of a computed GO TO must be INTEGER (a FIXED name or an integer '
                     'expression)',
     []),
  ],
})
E.update({
  'nosort_reads_later': [
    (4, 15, 'warning', "'W' is read here before DYNAMIC computes it: a NOSORT section runs where "
                       'it stands, so it sees the value of the evaluation before (0 at the '
                       'first)',
     [(6, 4, "'W' is computed here")]),
  ],
})
EXIT.update({'nosort_reads_later': 0})
E.update({
  'function_twice': [
    (3, 1, 'warning', 'FUNCTION TAB is given twice before the same END: this table replaces the '
                      'first',
     [(2, 1, 'first given here')]),
  ],
  'print_duplicate': [
    (4, 10, 'warning', "'Y' is named twice on this PRINT card: it is listed once",
     [(4, 7, 'first named here')]),
  ],
})
EXIT.update({'function_twice': 0, 'print_duplicate': 0})
E.update({
  'page_without_output': [
    (4, 1, 'warning', 'PAGE sets how the plots are drawn, but this run draws none (no OUTPUT or '
                      'PRTPLT card is in force): it changes nothing',
     []),
  ],
  'label_without_plot': [
    (4, 1, 'warning', 'LABEL heads the plot pages, but this run draws no plot (no OUTPUT or '
                      'PRTPLT card is in force): its text is not printed',
     []),
  ],
})
EXIT.update({'page_without_output': 0, 'label_without_plot': 0})
E.update({
  'timer_delt_below_delmin': [
    (3, 19, 'warning', 'TIMER DELT 1e-09, the first step of METHOD RKS, is below DELMIN 1e-06: '
                       'the first step is DELMIN',
     []),
  ],
})
EXIT.update({'timer_delt_below_delmin': 0})
E.update({
  'continue_after_stop': [
    (6, 1, 'warning', "after STOP, a card with C in column 1 is a FORTRAN comment: this CONTINUE "
                      "is ignored (CSMP's CONTINUE card goes before STOP; FORTRAN's CONTINUE "
                      'statement starts in column 7)',
     []),
  ],
})
EXIT.update({'continue_after_stop': 0})
E.update({
  # Accepted as they stand (docs/semantics.md, "lenient structure"): no diagnostic at all.
  'structure_no_end': [], 'structure_no_stop': [], 'structure_nosort_in_terminal': [],
  'structure_sort_without_nosort': [],
})
EXIT.update({'structure_no_end': 0, 'structure_no_stop': 0, 'structure_nosort_in_terminal': 0,
             'structure_sort_without_nosort': 0})
E.update({
  # A body card that did not parse: no cascade ("output not computed"), and the macros
  # that use the bad one are bad in turn (nothing expanded, nothing more said).
  'macro_body_unparsed_nested': [(2, 10, 'error', 'expected end of statement', [])],
  # An error in a body's nested call is the definition's: said once, at the first use.
  'macro_nested_error_once': [(5, 8, 'error', "MACRO 'M0' takes 1 argument, not 2",
                               [(1, 9, "'M0' is defined here"),
                                (7, 9, "in expansion of macro 'M1' called here")])],
})
E.update({
  # An error in a macro's body found after expansion is said at the first expansion
  # only (four uses would say it four times).
  'macro_body_error_once': [(2, 32, 'error', "unknown function 'FILTR'",
                             [(5, 9, "in expansion of macro 'LAG' called here")])],
})
# A state's error bound ABSERR + RELERR*|X| is 0 at TIME 0 (ABSERR 0, X(0) = 0): the state
# is named with its bounds, and the card that gives them.
E.update({
  'error_bound_zero_at_start': [(8, 1, 'error', "run 1: simulation failed at TIME = 0: the error "
                                "bound ABSERR + RELERR*|Y| of 'X' is zero (ABSERR 0, RELERR "
                                "0.0001, X = 0), which no step can meet",
                                [(5, 8, "the bounds of 'X' are given here")])],
})
EXIT.update({'error_bound_zero_at_start': 1})
E.update({
  'subscript_range_huge': [(7, 12, 'error',
                            "subscript 9007199254740992 is outside the bounds of 'A', 1 to 5",
                            [(3, 9, "'A' is declared here")])],
})
# -- end of diagnostics --


def card_lines(cards, line, col):
  # a tab shows expanded to the next multiple of 8 columns, as the column count reads it
  shown = ''.join(c if 32 <= ord(c) < 127 else '?' for c in cards[line - 1].expandtabs(8))
  return [f'{line:5d} | {shown}', f'{"":5s} | {" " * (col - 1)}^']


for name, diags in E.items():
  deck = os.path.join(here, name + '.csmp')
  raw = open(deck, 'rb').read().decode('latin-1')
  cards = [l.rstrip('\r') for l in raw.split('\n')]
  path = f'tests/errors/{name}.csmp'
  out = [f'exit: {EXIT.get(name, 65)}']
  for line, col, sev, msg, notes in diags:
    out.append(f'{path}:{line}:{col}: {sev}: {msg}')
    out += card_lines(cards, line, col)
    for nl, nc, nmsg in notes:
      out.append(f'{path}:{nl}:{nc}: note: {nmsg}')
      if nl != line:
        out += card_lines(cards, nl, nc)
  open(os.path.join(here, name + '.err'), 'w').write('\n'.join(out) + '\n')

for name, line in WHOLE.items():
  open(os.path.join(here, name + '.err'), 'w').write(f'exit: 65\n{line}\n')
