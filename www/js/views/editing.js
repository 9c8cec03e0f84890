// The editors' one way to change the run: `change` edits a copy of one
// section of the configuration ('rules', 'world' or 'learner') through the
// experiment; when the engine refuses it, the editor shows what is in force
// again and the page's message says why (the error names the field).
export function editSection(view, section, change) {
  view.report(() => {
    try {
      view.exp.edit(section, change);
    } catch (e) {
      view.render();
      throw e;
    }
  });
}
