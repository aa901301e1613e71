// The paper's three cases (issue 5): filled in once the core's cases module lands.
export class CasesPanel {
  constructor(app) {
    this.app = app;
  }
}
