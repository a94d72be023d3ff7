#pragma once

#include <string_view>

#include "bt/blackboard/blackboard.hpp"
#include "bt/script/script_enums.hpp"
#include "bt/script/script_program.hpp"

// Internal to bt/script: turns code into a Program.
namespace talon::bt::script_detail {

/// Parses `code`, resolving every blackboard name through `scope` and turning enum names
/// into constants. Throws ScriptSyntaxError with the column of the offending token.
///
/// Grammar, lowest precedence first (BT.CPP 4.10's binding powers):
///   program    := [statement] (';' [statement])*
///   statement  := assignment
///   assignment := ternary [(':=' | '=' | '+=' | '-=' | '*=' | '/=') assignment]
///   ternary    := or ['?' assignment ':' ternary]
///   or := and ('||' and)*          and := compare ('&&' compare)*
///   compare    := bitor (('==' | '!=' | '<' | '<=' | '>' | '>=') bitor)*   (chained)
///   bitor := bitand (('|' | '^') bitand)*      bitand := sum ('&' sum)*
///   sum := product (('+' | '-' | '..') product)*   product := unary (('*' | '/') unary)*
///   unary      := ('-' | '!' | '~') unary | primary
///   primary    := integer | real | string | true | false | name | '(' assignment ')'
Program Parse(std::string_view code, Blackboard& scope, const ScriptEnums& enums);

}  // namespace talon::bt::script_detail
