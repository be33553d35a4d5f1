# text: UTF-8, quoting values for messages, the Unicode locale, the bad-input error.
donut_layer(text DEPENDS  SOURCES
  printable.cpp
  unicode_locale.cpp
  utf8.cpp)
