# cmake -DTEMPLATE=page.html -DPAGE_JS=page.js -DMODULE_JS=X.js -DINLINE=ON|OFF -DOUT=F -P WebPage.cmake
# Writes the web page: page.js in the page, then Emscripten's JS inlined (ON: one self-contained
# file) or loaded from its file name (OFF: the site).
file(READ ${TEMPLATE} page)
file(READ ${PAGE_JS} page_js)
if(INLINE)
  file(READ ${MODULE_JS} module_js)
  # "</script" inside the inlined code would end the element early.
  string(FIND "${module_js}" "</script" at)
  if(NOT at EQUAL -1)
    message(FATAL_ERROR "${MODULE_JS} contains </script at ${at}: it cannot be inlined")
  endif()
  set(module "<script>\n${module_js}\n</script>")
else()
  set(module "<script src=\"${MODULE_JS}\"></script>")
endif()
string(REPLACE "@GIMBAL_PAGE_JS@" "${page_js}" page "${page}")
string(REPLACE "@GIMBAL_MODULE_SCRIPT@" "${module}" page "${page}")
file(WRITE ${OUT}.tmp "${page}")
file(RENAME ${OUT}.tmp ${OUT})
