// jQuery UI (the seed paper's widget library) as a module: its bundle is written for a global
// jQuery, so jQuery goes onto the page's global object before the bundle runs.
import jQuery from 'jquery';
import 'jquery-ui/dist/themes/base/jquery-ui.css';

globalThis.jQuery = jQuery;
await import('jquery-ui/dist/jquery-ui.js');

export default jQuery;
