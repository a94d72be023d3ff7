// The XML parser (bt/xml/xml_document.cpp, bt/xml/xml_characters.cpp) on bad input: one row
// per error it can raise, with the message and the line and column it must point at; and rows
// of valid input it must accept, so that a parser that rejects everything fails too.
#include <gtest/gtest.h>

#include <string>

#include "bt/xml/xml_document.hpp"

namespace talon::bt {
namespace {

struct ErrorRow {
  const char* name;  // the test's name: one error path of the parser
  std::string xml;
  std::string message_part;
  int line;
  int column;
};

// Columns count characters, so "é" (two bytes) moves the column by one.
const ErrorRow kErrorRows[] = {
    // Characters: checked before anything else, wherever they are.
    {"Utf16ByteOrderMark", std::string("\xFF\xFE<\0r\0", 6), "the file is UTF-16", 1, 1},
    {"NulByte", std::string("<root>\n  a\0b</root>", 19), "a NUL byte is not allowed", 2, 4},
    {"ControlCharacter", "<root>\x01</root>", "control character U+0001 is not allowed", 1, 7},
    {"Noncharacter", "<root>\n\xEF\xBF\xBE</root>", "U+FFFE is not a character XML allows", 2, 1},
    {"ContinuationByteWithoutLead", "<root a=\"\x80\"/>",
     "invalid UTF-8: byte 0x80 continues a character that never began", 1, 10},
    {"ByteThatNeverOccursInUtf8", "<root>\xFF</root>", "byte 0xFF never occurs in UTF-8", 1, 7},
    {"TruncatedSequence", "<root>caf\xE9</root>",
     "byte 0xE9 starts a 3-byte character that is cut short", 1, 10},
    {"TruncatedSequenceAtTheEnd", "<root/>\xC3", "byte 0xC3 starts a 2-byte character", 1, 8},
    {"OverlongTwoBytes", "<root>\xC0\xAF</root>", "an overlong 2-byte form of U+002F", 1, 7},
    {"OverlongThreeBytes", "<root>\xE0\x80\xAF</root>", "an overlong 3-byte form of U+002F", 1, 7},
    {"OverlongFourBytes", "<root>\xF0\x82\x82\xAC</root>", "an overlong 4-byte form of U+20AC", 1,
     7},
    {"SurrogateEncodedInUtf8", "<root>\n\xC3\xA9\xED\xA0\x80</root>",
     "encodes the surrogate U+D800", 2, 2},
    {"BeyondLastCodePoint", "<root>\xF4\x90\x80\x80</root>", "encodes U+110000, beyond U+10FFFF", 1,
     7},
    {"LeadByteBeyondLastCodePoint", "<root>\xF5\x80\x80\x80</root>", "beyond U+10FFFF", 1, 7},

    // The prolog and what follows the root element.
    {"NoRootElement", "<?xml version=\"1.0\"?>\n", "expected the root element", 2, 1},
    {"TextBeforeTheRoot", "hello <root/>", "expected the root element", 1, 1},
    {"ContentAfterTheRoot", "<root/>\n<second/>", "unexpected content after the root element", 2,
     1},
    {"UnterminatedCommentInTheProlog", "<!-- note\n<root/>", "unterminated comment", 1, 1},
    {"UnterminatedProcessingInstruction", "<?xml version=\"1.0\"\n<root/>",
     "unterminated processing instruction", 1, 1},
    {"DoctypeWithAnInternalSubset",
     "<!DOCTYPE root [\n  <!ENTITY speed \"2\">\n]>\n<root a=\"&speed;\"/>",
     "DOCTYPE with an internal subset is not supported", 1, 16},
    {"UnterminatedDoctype", "<!DOCTYPE root SYSTEM \"root.dtd", "unterminated DOCTYPE", 1, 1},
    {"SecondDoctype", "<!DOCTYPE root>\n<!DOCTYPE root>\n<root/>", "a second DOCTYPE", 2, 1},
    {"DoctypeAfterTheRoot", "<root/>\n<!DOCTYPE root>", "a DOCTYPE must come before the root", 2,
     1},

    // Tags.
    {"ElementNameMissing", "<root>\n  a < b\n</root>", "expected an element name after '<'", 2, 6},
    {"UnterminatedStartTag", "<root>\n<a b=\"1\"", "unterminated start tag", 2, 9},
    {"NoSpaceBeforeAnAttribute", "<root a=\"1\"b=\"2\"/>",
     "expected white space before an attribute", 1, 12},
    {"AttributeNameMissing", "<root a=\"1\" =\"2\"/>", "expected an attribute name, '>' or '/>'", 1,
     13},
    {"EqualsSignMissing", "<root\n  speed \"2\"/>", "expected '=' after attribute 'speed'", 2, 9},
    {"UnquotedValue", "<root speed=2/>", "expected a quoted value for attribute 'speed'", 1, 13},
    {"UnterminatedAttributeValue", "<root>\n<a b=\"1/>\n</root>", "unterminated attribute value", 2,
     6},
    {"LessThanInAttributeValue", "<root code=\"a < b\"/>",
     "'<' is not allowed in an attribute value; write &lt;", 1, 15},
    {"DuplicateAttribute", "<root a=\"\xC3\xA9\xC3\xA9\xC3\xA9\" a=\"x\"/>",
     "duplicate attribute 'a'", 1, 15},
    {"SlashWithoutGreaterThan", "<root/ >", "expected '/>'", 1, 6},
    {"EndTagNameMissing", "<root>\n</ root>", "expected the element's name after '</'", 2, 3},
    {"EndTagNotEndedByGreaterThan", "<root></root x>", "expected '>' to end </root>", 1, 14},
    {"EndTagDoesNotMatch", "<root>\n  <Sequence>\n  </Sequenc>\n</root>",
     "end tag </Sequenc> does not match <Sequence> opened at line 2", 3, 3},
    {"ElementNeverClosed", "<root>\n  <Sequence>\n", "element <Sequence> is never closed", 2, 3},
    {"UnterminatedCommentInContent", "<root>\n <!-- x\n</root>", "unterminated comment", 2, 2},
    {"UnterminatedProcessingInstructionInContent", "<root>\n  <?target data\n</root>",
     "unterminated processing instruction", 2, 3},
    {"UnterminatedCdataSection", "<root><![CDATA[a < b</root>", "unterminated CDATA section", 1, 7},

    // Entities and character references, in attribute values and in text.
    {"BareAmpersand", "<root code=\"a && b\"/>", "'&' must start an entity such as &amp;", 1, 15},
    {"EntityWithoutSemicolon", "<root>fish &amp chips</root>", "entity '&amp' needs a ';'", 1, 12},
    {"UnknownEntity", "<root>&nbsp;</root>", "unknown entity '&nbsp;'", 1, 7},
    {"CharacterReferenceWithoutDigits", "<root a=\"&#x;\"/>", "bad character reference '&#x;'", 1,
     10},
    {"CharacterReferenceWithUppercaseX", "<root a=\"&#X41;\"/>", "bad character reference '&#X41;'",
     1, 10},
    {"CharacterReferenceOfNul", "<root>\n&#0;</root>", "character reference '&#0;' is NUL", 2, 1},
    {"CharacterReferenceOfASurrogate", "<root a=\"x&#xD800;\"/>",
     "character reference '&#xD800;' is the surrogate U+D800", 1, 11},
    {"CharacterReferenceBeyondLastCodePoint", "<root>&#x110000;</root>",
     "character reference '&#x110000;' is beyond U+10FFFF", 1, 7},
    {"CharacterReferenceOfManyDigits", "<root>&#99999999999999999999;</root>", "is beyond U+10FFFF",
     1, 7},
    {"CharacterReferenceOfAControlCharacter", "<root>&#1;</root>",
     "character reference '&#1;' is U+0001, which XML 1.0 does not allow", 1, 7},
    {"CharacterReferenceOfANoncharacter", "<root>&#xFFFF;</root>", "is U+FFFF, which XML 1.0", 1,
     7},
};

class XmlParserErrors : public ::testing::TestWithParam<ErrorRow> {};

TEST_P(XmlParserErrors, NamesTheProblemAndWhereItIs) {
  const ErrorRow& row = GetParam();
  try {
    XmlDocument::Parse(row.xml, "tree.xml");
    ADD_FAILURE() << "parsed: " << row.xml;
  } catch (const LoadError& error) {
    ASSERT_EQ(error.diagnostics().size(), 1u);
    const Diagnostic& problem = error.diagnostics()[0];
    EXPECT_EQ(problem.message.rfind("malformed XML: ", 0), 0u) << problem.message;
    EXPECT_NE(problem.message.find(row.message_part), std::string::npos)
        << "message: " << problem.message << "\nexpected to contain: " << row.message_part;
    EXPECT_EQ(problem.location.file, "tree.xml");
    EXPECT_EQ(problem.location.line, row.line) << problem.ToString();
    EXPECT_EQ(problem.location.column, row.column) << problem.ToString();
  }
}

INSTANTIATE_TEST_SUITE_P(EveryErrorPath, XmlParserErrors, ::testing::ValuesIn(kErrorRows),
                         [](const ::testing::TestParamInfo<ErrorRow>& info) {
                           return std::string(info.param.name);
                         });

struct AcceptRow {
  const char* name;
  std::string xml;
  std::string root_text;  // the root's decoded, trimmed text
  std::string attribute;  // the root's attribute "a", decoded
};

const AcceptRow kAcceptRows[] = {
    {"MultibyteUtf8", "<root a=\"caf\xC3\xA9\">\xE4\xB8\xAD \xF0\x9F\x8E\x88</root>",
     "\xE4\xB8\xAD \xF0\x9F\x8E\x88", "caf\xC3\xA9"},
    {"LastCodePointsOfEachLength", "<root a=\"\x7F\xDF\xBF\">\xEF\xBF\xBD\xF4\x8F\xBF\xBF</root>",
     "\xEF\xBF\xBD\xF4\x8F\xBF\xBF", "\x7F\xDF\xBF"},
    {"CharacterReferences", "<root a=\"&#xE9;&#233;\">&#x10FFFF;&#x9;&#xD7FF;&#xE000;</root>",
     "\xF4\x8F\xBF\xBF\t\xED\x9F\xBF\xEE\x80\x80", "\xC3\xA9\xC3\xA9"},
    {"ReferenceWithLeadingZeros", "<root a=\"&#x0000000041;\"/>", "", "A"},
    {"PredefinedEntities", "<root a=\"&lt;&gt;&amp;&quot;&apos;\"/>", "", "<>&\"'"},
    {"ByteOrderMark", "\xEF\xBB\xBF<root a=\"x\"/>", "", "x"},
    {"DoctypeWithAQuotedBracket", "<!DOCTYPE root SYSTEM \"a[1]>.dtd\">\n<root a=\"x\"/>", "", "x"},
    {"TabsAndWindowsLineEndings", "<root\ta=\"x\">\r\n\ty\r\n</root>", "y", "x"},
};

class XmlParserAccepts : public ::testing::TestWithParam<AcceptRow> {};

TEST_P(XmlParserAccepts, ValidInputAndDecodesIt) {
  const AcceptRow& row = GetParam();
  try {
    const XmlDocument document = XmlDocument::Parse(row.xml, "tree.xml");
    EXPECT_EQ(document.root().name, "root");
    EXPECT_EQ(document.root().text, row.root_text);
    const XmlAttribute* a = document.FindAttribute(document.root(), "a");
    ASSERT_NE(a, nullptr);
    EXPECT_EQ(a->value, row.attribute);
  } catch (const LoadError& error) {
    ADD_FAILURE() << error.what();
  }
}

INSTANTIATE_TEST_SUITE_P(ValidInput, XmlParserAccepts, ::testing::ValuesIn(kAcceptRows),
                         [](const ::testing::TestParamInfo<AcceptRow>& info) {
                           return std::string(info.param.name);
                         });

TEST(XmlParserLocations, ColumnsAfterAByteOrderMarkCountFromTheFirstVisibleCharacter) {
  // Given a file that starts with a byte order mark, when an attribute on line 1 is located,
  // then its column is where an editor shows it, as if the mark were not there.
  const XmlDocument document = XmlDocument::Parse("\xEF\xBB\xBF<root a=\"x\"/>", "tree.xml");
  const SourceLocation where = document.LocationOf(*document.FindAttribute(document.root(), "a"));
  EXPECT_EQ(where.line, 1);
  EXPECT_EQ(where.column, 7);
}

TEST(XmlParserLocations, APlaceInAValueCountsAReferenceAsTheBytesItStandsFor) {
  // Given a value "&#xE9;&amp;x" (decoded: two bytes of e-acute, '&', 'x'),
  const XmlDocument document = XmlDocument::Parse("<root a=\"&#xE9;&amp;x\"/>", "tree.xml");
  const XmlAttribute& a = *document.FindAttribute(document.root(), "a");
  // when byte 4 of the decoded value (the x) is located, then it is the x in the file.
  EXPECT_EQ(document.LocationInValue(a, 4).column, 21);
  EXPECT_EQ(document.LocationInValue(a, 3).column, 16);  // the &amp;
}

}  // namespace
}  // namespace talon::bt
