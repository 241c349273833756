// CSMP statements: [label] body end-of-statement.
//
// The body is tried as an assignment first, but only when the statement has
// the shape `name [(...)] [, name [(...)]]... =` (so PRINTX=1 assigns PRINTX,
// and PARAM A=1 is a data statement); otherwise the first word must be a
// keyword of keywords.def, as a whole word. After a keyword the statement's
// shape is fixed, so every later mismatch is an expectation failure at its
// exact position.
#pragma once

#include <boost/spirit/home/x3.hpp>

#include "grammar/ast.hpp"
#include "grammar/ast_adapted.hpp"
#include "grammar/common.hpp"
#include "grammar/config.hpp"
#include "grammar/error_handler.hpp"
#include "grammar/expression_def.hpp"
#include "grammar/statement.hpp"

namespace csmp::grammar {

// --- keyword tables, built from keywords.def by shape

enum class Shape {
  Bare,
  Data,
  List,
  Directive,
  Options,
  Text,
  Method,
  Finish,
  Table,
  Function,
  Header,
  Rename,
  Call,
  Fortran
};

struct keyword_table : symbols<ast::Keyword> {
  explicit keyword_table(Shape want) {
#define CSMP_KEYWORD(id, spelling, shape)                              \
  if (Shape::shape == want && ast::Keyword::id != ast::Keyword::kGoTo) \
    add(spelling, ast::Keyword::id);
#include "keywords.def"
  }
};

inline const keyword_table bare_keywords{Shape::Bare};
inline const keyword_table data_keywords{Shape::Data};
inline const keyword_table list_keywords{Shape::List};
inline const keyword_table directive_keywords{Shape::Directive};
inline const keyword_table option_keywords{Shape::Options};
inline const keyword_table text_keywords{Shape::Text};
inline const keyword_table header_keywords{Shape::Header};
inline const keyword_table fortran_keywords{Shape::Fortran};  // GO is GO TO, below

/// A keyword of `table` as a whole word.
template <typename Table>
auto Keyword(Table const& table) {
  return x3::lexeme[table >> word_end];
}

struct finish_relation_table : symbols<std::string> {
  finish_relation_table() {
    for (const char* r :
         {"=", ".GT.", ">", ".GE.", ">=", ".LT.", "<", ".LE.", "<=", ".EQ.", ".NE."})
      add(r, r);
  }
};
inline const finish_relation_table finish_relation_sym;

// --- rules

struct label_class : annotate_loc {};
struct end_of_statement_class : annotate_loc {};
struct assignment_shape_class : annotate_loc {};
struct subscripts_class : annotate_loc {};
struct assignment_class : annotate_loc {};
struct bare_class : annotate_loc {};
struct repeat_count_class : annotate_loc {};
struct data_value_class : annotate_loc {};
struct plain_value_class : annotate_loc {};
struct data_values_class : annotate_loc {};
struct data_list_class : annotate_loc {};
struct data_rhs_class : annotate_loc {};
struct data_item_class : annotate_loc {};
struct data_items_class : annotate_loc {};
struct data_class : annotate_loc {};
struct list_item_class : annotate_loc {};
struct list_items_class : annotate_loc {};
struct list_class : annotate_loc {};
struct option_item_class : annotate_loc {};
struct option_items_class : annotate_loc {};
struct option_class : annotate_loc {};
struct text_class : annotate_loc {};
struct method_class : annotate_loc {};
struct relation_class : annotate_loc {};
struct finish_item_class : annotate_loc {};
struct finish_items_class : annotate_loc {};
struct finish_class : annotate_loc {};
struct table_values_class : annotate_loc {};
struct table_item_class : annotate_loc {};
struct table_items_class : annotate_loc {};
struct table_class : annotate_loc {};
struct function_pair_class : annotate_loc {};
struct function_values_class : annotate_loc {};
struct function_class : annotate_loc {};
struct names_class : annotate_loc {};
struct header_inputs_class : annotate_loc {};
struct header_class : annotate_loc {};
struct name_pair_class : annotate_loc {};
struct name_pairs_class : annotate_loc {};
struct rename_class : annotate_loc {};
struct call_statement_class : annotate_loc {};
struct go_to_class : annotate_loc {};
struct fortran_class : annotate_loc {};
struct body_class : annotate_loc {};
struct statement_class : annotate_loc, error_handler {};

using ast::DataValue;
using ast::Expression;
using ast::Identifier;

const x3::rule<label_class, unsigned> label = "statement number";
const x3::rule<end_of_statement_class> end_of_statement = "end of statement";
const x3::rule<assignment_shape_class> assignment_shape = "assignment";
const x3::rule<subscripts_class, std::vector<Expression>> subscripts = "subscripts";
const x3::rule<assignment_class, ast::Assignment> assignment = "assignment";
const x3::rule<bare_class, ast::BareStatement> bare_statement = "statement";
const x3::rule<repeat_count_class, unsigned> repeat_count = "repeat count";
const x3::rule<data_value_class, DataValue> data_value = "number";
const x3::rule<plain_value_class, DataValue> plain_value = "number";
const x3::rule<data_values_class, std::vector<DataValue>> data_values = "number";
const x3::rule<data_list_class, ast::DataList> data_list = "number list";
const x3::rule<data_rhs_class, ast::DataRhs> data_rhs = "number";
const x3::rule<data_item_class, ast::DataItem> data_item = "NAME=value";
const x3::rule<data_items_class, std::vector<ast::DataItem>> data_items = "NAME=value";
const x3::rule<data_class, ast::DataStatement> data_statement = "data statement";
const x3::rule<list_item_class, ast::ListItem> list_item = "name";
const x3::rule<list_items_class, std::vector<ast::ListItem>> list_items = "name";
const x3::rule<list_class, ast::ListStatement> list_statement = "list statement";
const x3::rule<option_item_class, ast::OptionItem> option_item = "option name";
const x3::rule<option_items_class, std::vector<ast::OptionItem>> option_items = "option name";
const x3::rule<option_class, ast::OptionStatement> option_statement = "option statement";
const x3::rule<text_class, ast::TextStatement> text_statement = "text statement";
const x3::rule<method_class, ast::MethodStatement> method_statement = "METHOD statement";
const x3::rule<relation_class, std::string> relation = "'=' or relational operator";
const x3::rule<finish_item_class, ast::FinishItem> finish_item = "FINISH condition";
const x3::rule<finish_items_class, std::vector<ast::FinishItem>> finish_items = "name";
const x3::rule<finish_class, ast::FinishStatement> finish_statement = "FINISH statement";
const x3::rule<table_values_class, std::vector<DataValue>> table_values = "number";
const x3::rule<table_item_class, ast::TableItem> table_item = "NAME(subscripts)=values";
const x3::rule<table_items_class, std::vector<ast::TableItem>> table_items = "name";
const x3::rule<table_class, ast::TableStatement> table_statement = "TABLE statement";
const x3::rule<function_pair_class, std::vector<DataValue>> function_pair = "(x,y) pair";
const x3::rule<function_values_class, std::vector<DataValue>> function_values = "number";
const x3::rule<function_class, ast::FunctionStatement> function_statement = "FUNCTION statement";
const x3::rule<names_class, std::vector<Identifier>> names = "name";
const x3::rule<header_inputs_class, std::vector<Identifier>> header_inputs = "'('";
const x3::rule<header_class, ast::HeaderStatement> header_statement = "header statement";
const x3::rule<name_pair_class, ast::NamePair> name_pair = "OLD=NEW";
const x3::rule<name_pairs_class, std::vector<ast::NamePair>> name_pairs = "name";
const x3::rule<rename_class, ast::RenameStatement> rename_statement = "RENAME statement";
const x3::rule<call_statement_class, ast::CallStatement> call_statement = "CALL statement";
const x3::rule<go_to_class> go_to = "'TO'";
const x3::rule<fortran_class, ast::FortranStatement> fortran_statement = "FORTRAN statement";
const x3::rule<body_class, ast::StatementBody> body = "statement";
const statement_type statement_rule = "statement";

// FORTRAN statement number: digits standing alone before the statement.
const auto label_def = x3::lexeme[x3::uint_ >> word_end >> !x3::ascii::lit('.')];
const auto end_of_statement_def = x3::eoi;

// --- assignment: Y = e, Y(I) = e, A, B = OUTSW(X, Y); subscripts also of data and TABLE
// items (grammar/expression_reader.hpp)
const auto assignment_shape_def = expression_reader_parser<Reads::kAssignmentShape>{};
const auto subscripts_def = expression_reader_parser<Reads::kSubscripts>{};
const auto assignment_def = expression_reader_parser<Reads::kAssignment>{};

const auto bare_statement_def = Keyword(bare_keywords);

// --- data: PARAM A=1.0, B=(1,2,3*4)
const auto repeat_count_def = x3::lexeme[x3::uint_ >> &x3::ascii::lit('*')] >> '*';
const auto data_value_def = -repeat_count >> real_token;
const auto plain_value_def = x3::attr(std::optional<unsigned>{}) >> real_token;
const auto data_values_def = data_value > *(',' > data_value);
const auto data_list_def = '(' > data_values > ')';
const auto data_rhs_def = data_list | data_value;
const auto data_item_def = identifier >> (subscripts | x3::attr(std::vector<Expression>{})) >
                           '=' > data_rhs;
const auto data_items_def = data_item % ',';
const auto data_statement_def = Keyword(data_keywords) > data_items;

// --- lists: PRINT X, C(1-5)   PRTPLT Z(,4.0,Y3)
const auto list_item_def = identifier >> (call_args | x3::attr(std::vector<Expression>{}));
const auto list_items_def = list_item % ',';
const auto list_statement_def =
    (Keyword(list_keywords) > list_items) |
    (Keyword(directive_keywords) >> (list_items | x3::attr(std::vector<ast::ListItem>{})));

// --- options: PAGE XYPLOT, WIDTH=50
const auto option_item_def = identifier >> -('=' > expression);
const auto option_items_def = option_item % ',';
const auto option_statement_def = Keyword(option_keywords) > option_items;

// --- TITLE / LABEL text, in its original case
const auto text_statement_def = Keyword(text_keywords) >> rest_raw_text;

const auto method_statement_def = Word("METHOD") > identifier;

// --- FINISH ALT=0.0, X .GT. 5000.
const auto relation_def = finish_relation_sym;
const auto finish_item_def = identifier > relation > expression;
const auto finish_items_def = finish_item % ',';
const auto finish_statement_def = Word("FINISH") > finish_items;

// --- TABLE A(1)=1.0, A(2-4)=3*2.0
const auto table_values_def = data_value % ',';
const auto table_item_def = identifier > subscripts > '=' > table_values;
const auto table_items_def = table_item % ',';
const auto table_statement_def = Word("TABLE") > table_items;

// --- FUNCTION F = 0.,0., 1.,2.   or   FUNCTION F = (0.,0.), (1.,2.)
const auto function_pair_def = '(' > plain_value > ',' > plain_value > ')';
const auto function_values_def = (function_pair % ',') | (plain_value % ',');
const auto function_statement_def = Word("FUNCTION") > identifier > '=' > function_values;

// --- PROCEDURE A,B=NAME(X,Y)   MACRO Y=LAG(X)
const auto names_def = identifier % ',';
const auto header_inputs_def = ('(' > (names | x3::attr(std::vector<Identifier>{})) > ')') |
                               x3::attr(std::vector<Identifier>{});
const auto header_statement_def =
    Keyword(header_keywords) > names > '=' > identifier > header_inputs;

// --- RENAME TIME=DISP, DELT=DX
const auto name_pair_def = identifier > '=' > identifier;
const auto name_pairs_def = name_pair % ',';
const auto rename_statement_def = Word("RENAME") > name_pairs;

// --- CALL DEBUG(1,0.0)   CALL RERUN
const auto call_statement_def = (Word("CALL") > identifier) >>
                                (call_args | x3::attr(std::vector<Expression>{}));

// --- FORTRAN: keyword + the rest as text. GO must be followed by TO.
const auto go_to_def = Word("TO");
const auto fortran_statement_def =
    (((Word("GO") > go_to) >> x3::attr(ast::Keyword::kGoTo)) | Keyword(fortran_keywords)) >>
    rest_text;

const auto body_def = (&assignment_shape >> assignment) | bare_statement | data_statement |
                      list_statement | option_statement | text_statement | method_statement |
                      finish_statement | table_statement | function_statement | header_statement |
                      rename_statement | call_statement | fortran_statement;

const auto statement_rule_def = (-label >> body) > end_of_statement;

BOOST_SPIRIT_DEFINE(label, end_of_statement, assignment_shape, subscripts, assignment,
                    bare_statement, repeat_count, data_value, data_values, plain_value, data_list,
                    data_rhs, data_item, data_items, data_statement, list_item, list_items,
                    list_statement, option_item, option_items, option_statement, text_statement,
                    method_statement, relation, finish_item, finish_items, finish_statement,
                    table_values, table_item, table_items, table_statement, function_pair,
                    function_values, function_statement, names, header_inputs, header_statement,
                    name_pair, name_pairs, rename_statement, call_statement, go_to,
                    fortran_statement, body)

// statement_type's ID is statement_class, declared in statement.hpp.
BOOST_SPIRIT_DEFINE(statement_rule)

}  // namespace csmp::grammar
