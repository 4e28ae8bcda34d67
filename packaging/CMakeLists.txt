# CPack DEB, desktop entry, AppStream metainfo, man pages.
