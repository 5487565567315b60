/* "Start over from the original" (book/_ext/live_links.py): the live version keeps a reader's edits
 * of a chapter in this origin's IndexedDB (JupyterLite's browser storage, database named by
 * contentsStorageName in lite/jupyter-lite.json). Deleting the chapter's saved copy makes the
 * original, served with the book, visible again; then the chapter opens live. */
function gearlibStartOver(event, database, path, href) {
  event.preventDefault();
  const go = () => { window.location.href = href; };
  if (!window.indexedDB) { go(); return false; }
  const request = indexedDB.open(database);
  // No saved copies at all: do not create the database, just open the chapter.
  request.onupgradeneeded = () => request.transaction.abort();
  request.onerror = go;
  request.onsuccess = () => {
    const db = request.result;
    const stores = ["files", "checkpoints"].filter((s) => db.objectStoreNames.contains(s));
    if (!stores.length) { db.close(); go(); return; }
    const tx = db.transaction(stores, "readwrite");
    stores.forEach((s) => tx.objectStore(s).delete(path));
    tx.oncomplete = () => { db.close(); go(); };
    tx.onerror = () => { db.close(); go(); };
  };
  return false;
}
