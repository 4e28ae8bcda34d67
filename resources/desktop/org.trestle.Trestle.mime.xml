<?xml version="1.0" encoding="UTF-8"?>
<!-- Trestle's own file types, so that a file manager or a browser (the batch inventory report's
     links) opens a .trestle project in Trestle. Installed to share/mime/packages. -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-trestle-project">
    <comment>Trestle annotation project</comment>
    <comment xml:lang="ko">Trestle 주석 프로젝트</comment>
    <sub-class-of type="application/vnd.sqlite3"/>
    <glob pattern="*.trestle"/>
  </mime-type>
</mime-info>
